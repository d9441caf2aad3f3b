#pragma once
// The graph editor: the timeline dock's second view (TimelinePanel's "Dope Sheet | Graph" switch). Each
// track's channels (x, y, z of the position, the rotation's angle in degrees; zoo/animation_clip.h) drawn as
// curves against frames, with their keys and Bézier handles, exactly as AnimationTrack evaluates them:
// position segments between keys are the cubics of zoo::channel_keys (curve_left / curve_right), steps and
// lines as the keys' interpolation says; rotations and extrapolation come from zoo::sample_channel (constant
// and linear extrapolation are straight, so two evaluated points draw them exactly).
//
//   ┌ [Normalize] [Only Selected] [Frame All]                                                           ┐
//   │ channels          │ 0    5    10 |  15   20 ...                   ruler (drag: move the playhead) │
//   │ ▣ foot.L          │        ╭──●──╮                                                               │
//   │   ▣ x  (red)      │   ●───╯   |   ╰──●                 curves, keys (squares), handles of the     │
//   │   ▣ y  (green)    │            |                        curves with a selected key (round ends)   │
//
// Mouse: click a key selects it (Shift+click toggles), a drag in empty space box-selects (Shift adds); drag
// a key to move the selected keys in frame (whole frames; Ctrl: free) and value; drag a handle (the handles
// of curves with a selected key are shown): aligned keeps the opposite side collinear, an auto handle turns
// aligned and a vector one free (AnimationTrack::set_handle, as Blender does). Middle drag pans, the wheel
// zooms the frame axis, Ctrl+wheel the value axis, both about the cursor; the wheel over the channel list
// scrolls it. The ruler and the playhead line move the current frame as in the dope sheet. Channel list: the
// box toggles a channel's visibility (a track's box: all its channels), a click on a channel's name selects
// its keys, on a track's name its joint. Keys (view focused): V handle type, T interpolation, Shift+E
// extrapolation (menus), Home frame all, A select all, Alt+A none, Delete. Right-click: the same menus.
//
// The position's three coordinates share their keys' frames and interpolation (AnimationKey): moving an x key
// in time moves that key's y and z with it, setting the interpolation or deleting an x key does the same to
// y and z; values and handles are per coordinate. A rotation key's value is its angle (0..180°): dragging it
// keeps the axis (a key at 0° takes the axis of a neighbouring key, or the up axis).
//
// Every edit is one undo step (Document::change_clip; a drag merges its moves under one key from
// Document::begin_key_drag, which also poses the frame exactly when it ends). The key selection is the graph
// editor's own view state (per channel); extrapolation applies to the tracks of the selected keys, or to the
// selected joint's track.
#include <QPolygonF>
#include <QImage>
#include <QPoint>
#include <QRect>
#include <QWidget>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "zoo/animation_curve.h"
#include "zoo/ui/document.h"

class QCheckBox;
class QMenu;

namespace zoo::ui {

/// A key of one channel: the track (AnimationClip::tracks index), the channel and the key's frame.
struct GraphKey {
  int track = -1;
  AnimationChannel channel = AnimationChannel::X;
  double frame = 0;
  auto operator<=>(const GraphKey&) const = default;
};
using GraphKeySelection = std::set<GraphKey>;

class GraphView : public QWidget {
  Q_OBJECT

 public:
  explicit GraphView(Document* doc, QWidget* parent = nullptr);

  /// One row of the channel list: a track's header (channel nullopt) or one of its channels.
  struct Row {
    int track = -1;
    std::optional<AnimationChannel> channel;
  };
  const std::vector<Row>& rows() const { return rows_; }
  /// x red, y green, z blue, rotation yellow.
  static QColor channel_colour(AnimationChannel c);
  static QString channel_name(AnimationChannel c);

  bool channel_visible(int track, AnimationChannel c) const;
  void set_channel_visible(int track, AnimationChannel c, bool visible);
  /// Each curve scaled to -1..1 (its range over its keys and the curve's control points between them).
  bool normalized() const { return normalized_; }
  void set_normalized(bool on);
  /// Only the selected joint's curves (all curves when the selected joint has no track).
  bool only_selected() const { return only_selected_; }
  void set_only_selected(bool on);
  /// Home: fits the visible curves' keys and handles (and the clip's range) into the view.
  void frame_all();

  // ---- geometry (widget coordinates), for painting, hit tests and the tests ----
  static constexpr int kListWidth = 170;
  static constexpr int kRulerHeight = 24;
  static constexpr int kRowHeight = 18;
  struct ViewRange {
    double f0 = 0, f1 = 48, v0 = -1, v1 = 1;  ///< frames and (displayed) values at the graph's edges
  };
  const ViewRange& view_range() const { return view_; }
  void set_view_range(const ViewRange& r);
  QRect graph_rect() const;
  double frame_to_x(double frame) const;
  double x_to_frame(double x) const;
  /// A channel value's place / the value at a height (through the channel's normalisation when it is on).
  double value_to_y(int track, AnimationChannel c, double value) const;
  double y_to_value(int track, AnimationChannel c, double y) const;
  /// A key's point, or nullopt when the key does not exist.
  std::optional<QPointF> key_point(const GraphKey& k) const;
  /// A key's handle end (left or right; as the user drags it: the effective handle), or nullopt.
  std::optional<QPointF> handle_point(const GraphKey& k, bool right) const;
  /// Whether a key's handles are drawn (and can be dragged): position keys of curves with a selected key.
  bool handles_shown(const GraphKey& k) const;
  /// The key under `pos` (within a few pixels; visible curves only), or nullopt.
  std::optional<GraphKey> key_at(const QPoint& pos) const;
  struct HandleRef {
    GraphKey key;
    bool right = false;
  };
  std::optional<HandleRef> handle_at(const QPoint& pos) const;
  /// The curve as drawn (a polyline in widget coordinates), for the tests; empty when hidden.
  QPolygonF drawn_curve(int track, AnimationChannel c) const;
  /// Row index under a point of the channel list, or -1.
  int row_at(const QPoint& pos) const;
  QRect row_rect(int row) const;
  /// The visibility box of a row of the channel list.
  QRect visibility_box(int row) const;

  // ---- selection (view state) and edits (each one undo step; false: nothing to do, message emitted) ----
  const GraphKeySelection& selection() const { return selection_; }
  void set_selection(GraphKeySelection keys);
  void select_all(bool select);
  bool set_selected_handle_type(HandleType type);
  bool set_selected_interpolation(Interpolation interpolation);
  bool set_extrapolation(Extrapolation extrapolation);
  bool delete_selected_keys();
  /// The menus of V, T and Shift+E (and the right-click menu), filled with their actions.
  void fill_handle_type_menu(QMenu& menu);
  void fill_interpolation_menu(QMenu& menu);
  void fill_extrapolation_menu(QMenu& menu);

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 Q_SIGNALS:
  void normalizedChanged(bool on);
  void onlySelectedChanged(bool on);

 protected:
  void paintEvent(QPaintEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  bool event(QEvent* e) override;
  void contextMenuEvent(QContextMenuEvent* e) override;

 private:
  /// What is drawn of one channel, rebuilt when the clip changes.
  struct Curve {
    int track = -1;
    AnimationChannel channel = AnimationChannel::X;
    std::vector<CurveKey> keys;
    double lo = 0, hi = 0;                   ///< value range over the keys and the curve between them (normalisation)
    QPolygonF line;                          ///< the curve as drawn: widget coordinates for the view it was built for
    std::vector<CurveSample> samples;        ///< rotation: the keyed range sampled (frames, degrees)
    std::vector<RotationKey> rotation_keys;  ///< what `samples` were taken from
    Extrapolation extrapolation = Extrapolation::Constant;
    bool path_valid = false;  ///< `line` is for the current view
  };
  const Curve* curve(int track, AnimationChannel c) const;
  bool curve_shown(const Curve& c) const;
  std::string track_id(int track) const;
  void rebuild();              // rows and curves after a clip change
  void rebuild_paths() const;  // the curves' paths for the current view (lazy)
  void invalidate_paths();     // the view changed: every curve's path is rebuilt at the next paint
  void build_path(Curve& c) const;
  double display_of(const Curve& c, double value) const;
  double value_of(const Curve& c, double display) const;
  void prune_selection();
  std::optional<size_t> key_index(const GraphKey& k) const;
  void paint_ruler(QPainter& p) const;
  void paint_list(QPainter& p) const;
  void paint_grid(QPainter& p) const;
  void paint_layer(QImage& layer) const;  // grid, curves, handles, keys
  void list_press(const QPoint& pos);
  void drag_keys(const QPoint& pos, bool snap);
  void drag_handle(const QPoint& pos);
  void scrub_to(double x);
  void zoom(double factor_frames, double factor_values, const QPointF& about);
  void show_menu(void (GraphView::*fill)(QMenu&), const QPoint& global);
  /// change_clip with an InvalidInput turned into a message (nothing pushed).
  bool commit(AnimationClip clip, const QString& text, int merge_key = 0);

  enum class Drag { None, Scrub, Keys, Handle, Band, Pan };

  Document* doc_;
  std::vector<Row> rows_;
  mutable std::vector<Curve> curves_;
  std::vector<AnimationTrack> built_from_;  // the clip's tracks that curves_ were made from (rebuild)
  mutable bool paths_valid_ = false;
  QImage layer_;  // paint_layer's result, redrawn when what it shows changed
  mutable bool layer_valid_ = false;
  GraphKeySelection layer_selection_;  // the selection and the selected joint it was drawn with
  int layer_joint_ = -2;
  std::set<std::pair<std::string, int>> hidden_;  // (track id, channel) not shown
  bool normalized_ = false;
  bool only_selected_ = false;
  bool framed_once_ = false;  // the first clip with keys is framed automatically
  ViewRange view_;
  int list_scroll_ = 0;
  GraphKeySelection selection_;

  Drag drag_ = Drag::None;
  QPoint press_pos_;
  AnimationClip drag_clip_;           // the clip when the drag started
  GraphKeySelection drag_selection_;  // the selection when it started
  HandleRef drag_handle_;
  ViewRange drag_view_;
  int drag_merge_key_ = 0;  // 0 until the drag changed something
  bool band_additive_ = false;
  QRect band_;
  int menu_track_ = -1;  // the extrapolation menu of a track's row (the channel list's right-click)
};

/// The graph editor page of the timeline dock: its toolbar (Normalize, Only Selected, Frame All) and the view.
class GraphEditor : public QWidget {
  Q_OBJECT

 public:
  explicit GraphEditor(Document* doc, QWidget* parent = nullptr);
  GraphView* view() const { return view_; }

 private:
  GraphView* view_ = nullptr;
  QCheckBox* normalize_ = nullptr;
  QCheckBox* only_selected_ = nullptr;
};

}  // namespace zoo::ui
