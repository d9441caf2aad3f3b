#pragma once
// The timeline / dope sheet: the document's animation clip (Document::clip()) drawn as one row per animated
// or animatable handle, with the keys as diamonds, a frame ruler with the current-frame cursor, and the
// playback controls. It only reads the document and calls its edit functions (every key edit is one undo
// step there); the current frame and the key selection are the document's view state.
//
//   ┌ ▶ ⟳ loop  fps [24]  first [0]  last [47]  frame [12]            frame 12 · dropped 3 frames ┐
//   │           0    5    10 |  15   20 ...                                   ruler (drag: scrub)  │
//   │ foot.L       ◆         ◆       ■                                     keys (◆ smooth, ▲ linear, │
//   │ head              ◆    |                                                    ■ constant)      │
//
// Mouse: drag in the ruler scrubs (live interactive pose; the frame is posed exactly as bake() does when the
// button is released); click a key selects it, Shift+click toggles, drag a selected key moves the selection
// (one undo step); drag in empty space draws a rubber band; a click on a row's label selects its joint;
// right-click: interpolation, copy, paste, delete. Keys when the dope sheet has focus: Delete, Ctrl+C,
// Ctrl+V. Window-wide (TimelinePanel's actions): Space play / pause, I key the selected handle, Shift+I key
// all handles, ',' / '.' previous / next key.
//
// Playback: a QTimer ticks often and a QElapsedTimer says which frame real time has reached at the clip's
// fps; that frame is shown (posed with the interactive solve), skipping frames when posing cannot keep up
// (counted: "dropped N frames"). With loop on it wraps to the first frame, otherwise it stops at the last.
// Pausing poses the frame exactly.
#include <QElapsedTimer>
#include <QPoint>
#include <QRect>
#include <QWidget>
#include <optional>
#include <vector>

#include "zoo/ui/document.h"

class QAction;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QTimer;
class QToolButton;

namespace zoo::ui {

/// The dope sheet: ruler, cursor, one row per handle / track, key diamonds.
class TimelineView : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineView(Document* doc, QWidget* parent = nullptr);

  /// One row: a handle joint and/or a track of the clip.
  struct Row {
    int joint = -1;  ///< joint index, -1 for a track the skeleton cannot show (pseudo vertex, unknown joint)
    int track = -1;  ///< track index in the clip, -1 for a handle without a track
    QString label;
  };
  const std::vector<Row>& rows() const { return rows_; }
  /// Row index of a track, or -1.
  int row_of_track(int track) const;

  // Geometry (widget coordinates), for painting, hit tests and the tests.
  static constexpr int kLabelWidth = 120;
  static constexpr int kRulerHeight = 24;
  static constexpr int kRowHeight = 20;
  double frame_to_x(double frame) const;
  double x_to_frame(double x) const;
  int row_center_y(int row) const { return kRulerHeight + row * kRowHeight + kRowHeight / 2; }
  /// Centre of a key's diamond.
  QPoint key_position(int track, double frame) const;
  /// The key under `pos` (within a few pixels), or nullopt.
  std::optional<KeyRef> key_at(const QPoint& pos) const;
  /// Keys of a track before the clip's first frame and after its last: kept and evaluated (they shape the
  /// curve at the ends), drawn as an arrow at that end of the row, with a tooltip.
  struct OutOfRange {
    int before = 0, after = 0;
  };
  OutOfRange keys_outside_range(int track) const;
  /// Centre of a row's arrow for keys outside the range, at the left (before) or right (after) end.
  QPoint outside_marker_position(int row, bool after) const;
  /// The tooltip of the arrow at `pos` ("3 keys after frame 23, …"), or empty where there is none.
  QString outside_marker_tooltip(const QPoint& pos) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 Q_SIGNALS:
  /// Scrubbing in the ruler started (true) / ended (false).
  void scrubbing(bool active);

 protected:
  void paintEvent(QPaintEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  bool event(QEvent* e) override;
  void contextMenuEvent(QContextMenuEvent* e) override;

 private:
  void rebuild_rows();
  void scrub_to(double x);
  enum class Drag { None, Scrub, Keys, Band };

  Document* doc_;
  std::vector<Row> rows_;
  Drag drag_ = Drag::None;
  QPoint press_pos_;
  int key_drag_key_ = 0;   // merge key of a key drag (0 until the keys actually moved)
  int applied_delta_ = 0;  // frames the selection has been moved by in this drag
  bool band_additive_ = false;
  KeySelection band_base_;  // selection before a Shift rubber band
  QRect band_;
};

/// The bottom dock's content: playback controls, clip timing and the dope sheet.
class TimelinePanel : public QWidget {
  Q_OBJECT

 public:
  explicit TimelinePanel(Document* doc, QWidget* parent = nullptr);

  TimelineView* view() const { return view_; }
  bool is_playing() const { return playing_; }
  void play();
  void pause();
  void toggle_playback();
  bool loop() const;
  void set_loop(bool loop);
  /// Frames skipped since playback last started, because posing could not keep up with the fps.
  int dropped_frames() const { return dropped_; }
  /// Frames shown since playback last started (for the tests).
  int frames_shown() const { return shown_; }

 Q_SIGNALS:
  void playbackChanged(bool playing);
  /// "dropped 3 frames" and the like, for the status bar.
  void statusText(const QString& text);

 private:
  void sync_from_document();
  /// The frame number turns orange while the pose at this frame differs from the keys (unkeyed_tracks).
  void show_unkeyed();
  void tick();
  void update_status();
  void jump_to_key(bool next);

  Document* doc_;
  TimelineView* view_ = nullptr;
  QToolButton* play_ = nullptr;
  QToolButton* record_ = nullptr;  // auto-key
  QCheckBox* loop_ = nullptr;
  QDoubleSpinBox* fps_ = nullptr;
  QSpinBox* first_ = nullptr;
  QSpinBox* last_ = nullptr;
  QSpinBox* frame_ = nullptr;
  QLabel* status_ = nullptr;
  QTimer* timer_ = nullptr;
  QElapsedTimer clock_;
  bool playing_ = false;
  int start_frame_ = 0;  // frame shown when the clock started
  int dropped_ = 0;
  int shown_ = 0;
  int timing_merge_key_[3] = {0, 0, 0};  // fps, first, last: steps until the box finishes editing merge
};

}  // namespace zoo::ui
