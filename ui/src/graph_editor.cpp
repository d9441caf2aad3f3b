// The graph editor (graph_editor.h): channel rows, the curves as drawn, the view's geometry and painting.
// Interaction and edits: graph_editor_edit.cpp.
#include "zoo/ui/graph_editor.h"

#include "graph_editor_style.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLineF>
#include <QPainter>
#include <QResizeEvent>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

namespace zoo::ui {

using namespace graph_detail;

// ---- GraphView: rows and curves ---------------------------------------------------------------------------

GraphView::GraphView(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName(QStringLiteral("graphView"));
  setFocusPolicy(Qt::StrongFocus);
  setToolTip(
      tr("Graph editor: click / Shift+click / drag a box to select keys, drag keys and handles; "
         "V handle type, T interpolation, Shift+E extrapolation, Home frame all; middle drag pans, "
         "wheel zooms frames, Ctrl+wheel values."));
  connect(doc_, &Document::changed, this, [this](const DocumentChange& c) {
    if (c.has(DocumentChange::Reset)) {
      framed_once_ = false;
      selection_.clear();
      list_scroll_ = 0;
    }
    if (c.any(DocumentChange::Reset | DocumentChange::Clip | DocumentChange::Skeleton)) rebuild();
  });
  connect(doc_, &Document::currentFrameChanged, this, [this] { update(); });
  connect(doc_, &Document::selectionChanged, this, [this] {
    if (only_selected_) invalidate_paths();
    update();
  });
  rebuild();
}

QColor GraphView::channel_colour(AnimationChannel c) {
  switch (c) {
    case AnimationChannel::X: return QColor(235, 80, 80);
    case AnimationChannel::Y: return QColor(110, 215, 90);
    case AnimationChannel::Z: return QColor(90, 150, 255);
    case AnimationChannel::Rotation: return QColor(240, 210, 60);
  }
  return Qt::gray;
}

QString GraphView::channel_name(AnimationChannel c) {
  switch (c) {
    case AnimationChannel::X: return tr("X location");
    case AnimationChannel::Y: return tr("Y location");
    case AnimationChannel::Z: return tr("Z location");
    case AnimationChannel::Rotation: return tr("Rotation (°)");
  }
  return {};
}

std::string GraphView::track_id(int track) const {
  const auto& tracks = doc_->clip().tracks;
  if (track < 0 || track >= static_cast<int>(tracks.size())) return {};
  const AnimationTrack& t = tracks[static_cast<size_t>(track)];
  return t.joint.empty() ? "#" + std::to_string(t.pseudo_vertex) : t.joint;
}

bool GraphView::channel_visible(int track, AnimationChannel c) const {
  return !hidden_.count({track_id(track), static_cast<int>(c)});
}

void GraphView::set_channel_visible(int track, AnimationChannel c, bool visible) {
  const std::pair<std::string, int> id{track_id(track), static_cast<int>(c)};
  if (visible == !hidden_.count(id)) return;
  if (visible)
    hidden_.erase(id);
  else
    hidden_.insert(id);
  // Hidden keys cannot be edited: they leave the selection.
  std::erase_if(selection_, [&](const GraphKey& k) { return k.track == track && k.channel == c && !visible; });
  invalidate_paths();
  update();
}

void GraphView::set_normalized(bool on) {
  if (on == normalized_) return;
  normalized_ = on;
  const ViewRange before = view_;
  frame_all();
  view_.f0 = before.f0;  // the frames stay; only the value axis is refitted
  view_.f1 = before.f1;
  invalidate_paths();
  update();
  Q_EMIT normalizedChanged(on);
}

void GraphView::set_only_selected(bool on) {
  if (on == only_selected_) return;
  only_selected_ = on;
  invalidate_paths();
  update();
  Q_EMIT onlySelectedChanged(on);
}

namespace {

/// The curve of `track`'s channel `c` in `curves` (sorted by track, then channel, as rebuild() makes them), or null.
template <class Curves>
auto find_curve(Curves& curves, int track, AnimationChannel c) -> decltype(&curves[0]) {
  auto it = std::lower_bound(curves.begin(), curves.end(), std::pair{track, c}, [](const auto& a, const auto& b) {
    return std::pair{a.track, a.channel} < b;
  });
  return it != curves.end() && it->track == track && it->channel == c ? &*it : nullptr;
}

}  // namespace

void GraphView::rebuild() {
  const AnimationClip& clip = doc_->clip();
  // During a drag the normalisation stays as it was (the keys under the cursor must not rescale).
  const bool dragging = drag_ == Drag::Keys || drag_ == Drag::Handle;
  std::vector<Curve> previous;
  previous.swap(curves_);
  rows_.clear();
  // A track that did not change keeps its curves, paths included (a key drag changes one track of many).
  // Which tracks are shown depends on their ids, so a change of the track list rebuilds every path.
  const bool same_tracks = built_from_.size() == clip.tracks.size() &&
                           std::equal(clip.tracks.begin(), clip.tracks.end(), built_from_.begin(),
                                      [](const AnimationTrack& a, const AnimationTrack& b) {
                                        return a.joint == b.joint && a.pseudo_vertex == b.pseudo_vertex;
                                      });
  auto unchanged = [&](int t) {
    return same_tracks && built_from_[static_cast<size_t>(t)] == clip.tracks[static_cast<size_t>(t)];
  };
  for (int t = 0; t < static_cast<int>(clip.tracks.size()); ++t) {
    const AnimationTrack& track = clip.tracks[static_cast<size_t>(t)];
    if (track.keys.empty() && track.rotation_keys.empty()) continue;
    rows_.push_back({t, std::nullopt});
    const bool keep = unchanged(t);
    for (AnimationChannel c :
         {AnimationChannel::X, AnimationChannel::Y, AnimationChannel::Z, AnimationChannel::Rotation}) {
      if ((c == AnimationChannel::Rotation ? track.rotation_keys.empty() : track.keys.empty())) continue;
      rows_.push_back({t, c});
      if (Curve* o = keep ? find_curve(previous, t, c) : nullptr) {
        curves_.push_back(std::move(*o));
        continue;
      }
      Curve cv;
      cv.track = t;
      cv.channel = c;
      cv.keys = channel_keys(track, c);
      cv.lo = std::numeric_limits<double>::infinity();
      cv.hi = -cv.lo;
      for (const CurveKey& k : cv.keys)
        for (double v : {k.value, k.curve_left_value, k.curve_right_value}) {
          cv.lo = std::min(cv.lo, v);
          cv.hi = std::max(cv.hi, v);
        }
      if (const Curve* o = dragging ? find_curve(previous, t, c) : nullptr) {
        cv.lo = o->lo;
        cv.hi = o->hi;
      }
      if (c == AnimationChannel::Rotation) {  // sampled once per change of the track's rotation keys
        for (const Curve& o : previous)
          if (o.channel == c && o.rotation_keys == track.rotation_keys && o.extrapolation == track.extrapolation) {
            cv.samples = o.samples;
            break;
          }
        if (cv.samples.empty()) {
          const double f0 = track.rotation_keys.front().frame, f1 = track.rotation_keys.back().frame;
          const int steps = static_cast<int>(
              std::min<size_t>(100000, kRotationSamples * std::max<size_t>(1, track.rotation_keys.size() - 1)));
          cv.samples = sample_channel(track, c, f0, f1, steps);
        }
        cv.rotation_keys = track.rotation_keys;
        cv.extrapolation = track.extrapolation;
      }
      curves_.push_back(std::move(cv));
    }
  }
  built_from_ = clip.tracks;
  prune_selection();
  paths_valid_ = false;  // the new and changed curves' paths
  if (!same_tracks) invalidate_paths();
  if (!framed_once_ && !curves_.empty() && drag_ == Drag::None) {
    framed_once_ = true;
    frame_all();
  }
  update();
}

const GraphView::Curve* GraphView::curve(int track, AnimationChannel c) const { return find_curve(curves_, track, c); }

bool GraphView::curve_shown(const Curve& c) const {
  if (!channel_visible(c.track, c.channel)) return false;
  if (only_selected_) {
    const int sel = doc_->selected_joint();
    const int t = sel >= 0 ? doc_->track_of_joint(sel) : -1;
    if (t >= 0 && c.track != t) return false;
  }
  return true;
}

std::optional<size_t> GraphView::key_index(const GraphKey& k) const {
  const auto& tracks = doc_->clip().tracks;
  if (k.track < 0 || k.track >= static_cast<int>(tracks.size())) return std::nullopt;
  const AnimationTrack& t = tracks[static_cast<size_t>(k.track)];
  auto find = [&](const auto& keys) -> std::optional<size_t> {
    auto it = std::lower_bound(keys.begin(), keys.end(), k.frame, [](const auto& a, double f) { return a.frame < f; });
    if (it == keys.end() || it->frame != k.frame) return std::nullopt;
    return static_cast<size_t>(it - keys.begin());
  };
  return k.channel == AnimationChannel::Rotation ? find(t.rotation_keys) : find(t.keys);
}

void GraphView::prune_selection() {
  std::erase_if(selection_,
                [this](const GraphKey& k) { return !key_index(k) || !channel_visible(k.track, k.channel); });
}

void GraphView::set_selection(GraphKeySelection keys) {
  selection_ = std::move(keys);
  prune_selection();
  update();
}

void GraphView::select_all(bool select) {
  GraphKeySelection s;
  if (select)
    for (const Curve& c : curves_)
      if (curve_shown(c))
        for (const CurveKey& k : c.keys) s.insert({c.track, c.channel, k.frame});
  set_selection(std::move(s));
}

// ---- geometry ---------------------------------------------------------------------------------------------

QRect GraphView::graph_rect() const {
  return QRect(kListWidth, kRulerHeight, std::max(1, width() - kListWidth), std::max(1, height() - kRulerHeight));
}

void GraphView::set_view_range(const ViewRange& r) {
  if (!(std::isfinite(r.f0) && std::isfinite(r.f1) && std::isfinite(r.v0) && std::isfinite(r.v1))) return;
  if (!(r.f1 - r.f0 > 1e-6) || !(r.v1 - r.v0 > 1e-12)) return;  // too deep a zoom: refused
  if (r.f1 - r.f0 > 1e7 || r.v1 - r.v0 > 1e12) return;
  view_ = r;
  invalidate_paths();
  update();
}

double GraphView::frame_to_x(double frame) const {
  const QRect g = graph_rect();
  return g.left() + (frame - view_.f0) * g.width() / (view_.f1 - view_.f0);
}

double GraphView::x_to_frame(double x) const {
  const QRect g = graph_rect();
  return view_.f0 + (x - g.left()) * (view_.f1 - view_.f0) / g.width();
}

double GraphView::display_of(const Curve& c, double value) const {
  if (!normalized_) return value;
  const double mid = 0.5 * (c.lo + c.hi), half = 0.5 * (c.hi - c.lo);
  if (!(half > 1e-9 * std::max(1.0, std::abs(mid)))) return value - mid;  // a flat curve lies at 0
  return (value - mid) / half;
}

double GraphView::value_of(const Curve& c, double display) const {
  if (!normalized_) return display;
  const double mid = 0.5 * (c.lo + c.hi), half = 0.5 * (c.hi - c.lo);
  if (!(half > 1e-9 * std::max(1.0, std::abs(mid)))) return display + mid;
  return mid + display * half;
}

double GraphView::value_to_y(int track, AnimationChannel c, double value) const {
  const Curve* cv = curve(track, c);
  const double d = cv ? display_of(*cv, value) : value;
  const QRect g = graph_rect();
  return g.top() + g.height() - (d - view_.v0) * g.height() / (view_.v1 - view_.v0);
}

double GraphView::y_to_value(int track, AnimationChannel c, double y) const {
  const QRect g = graph_rect();
  const double d = view_.v0 + (g.top() + g.height() - y) * (view_.v1 - view_.v0) / g.height();
  const Curve* cv = curve(track, c);
  return cv ? value_of(*cv, d) : d;
}

std::optional<QPointF> GraphView::key_point(const GraphKey& k) const {
  const Curve* c = curve(k.track, k.channel);
  if (!c) return std::nullopt;
  for (const CurveKey& ck : c->keys)
    if (ck.frame == k.frame) return QPointF(frame_to_x(ck.frame), value_to_y(k.track, k.channel, ck.value));
  return std::nullopt;
}

std::optional<QPointF> GraphView::handle_point(const GraphKey& k, bool right) const {
  const Curve* c = curve(k.track, k.channel);
  if (!c || k.channel == AnimationChannel::Rotation) return std::nullopt;
  for (const CurveKey& ck : c->keys)
    if (ck.frame == k.frame)
      return right ? QPointF(frame_to_x(ck.right_frame), value_to_y(k.track, k.channel, ck.right_value))
                   : QPointF(frame_to_x(ck.left_frame), value_to_y(k.track, k.channel, ck.left_value));
  return std::nullopt;
}

bool GraphView::handles_shown(const GraphKey& k) const {
  if (k.channel == AnimationChannel::Rotation) return false;
  auto it = selection_.lower_bound({k.track, k.channel, -std::numeric_limits<double>::infinity()});
  return it != selection_.end() && it->track == k.track && it->channel == k.channel;
}

std::optional<GraphKey> GraphView::key_at(const QPoint& pos) const {
  if (!graph_rect().contains(pos)) return std::nullopt;
  std::optional<GraphKey> best;
  double best_d = kKeyHalf + 3;
  for (const Curve& c : curves_) {
    if (!curve_shown(c)) continue;
    for (const CurveKey& k : c.keys) {
      const double x = frame_to_x(k.frame);
      if (std::abs(x - pos.x()) > best_d) continue;
      const double d = std::max(std::abs(x - pos.x()), std::abs(value_to_y(c.track, c.channel, k.value) - pos.y()));
      // Ties (keys at the same place) go to a selected key, so a selection on top can be dragged.
      const GraphKey gk{c.track, c.channel, k.frame};
      if (d < best_d || (d == best_d && selection_.count(gk))) {
        best_d = d;
        best = gk;
      }
    }
  }
  return best;
}

std::optional<GraphView::HandleRef> GraphView::handle_at(const QPoint& pos) const {
  if (!graph_rect().contains(pos)) return std::nullopt;
  std::optional<HandleRef> best;
  double best_d = kHandleRadius + 3;
  for (const Curve& c : curves_) {
    if (!curve_shown(c) || c.channel == AnimationChannel::Rotation) continue;
    if (!handles_shown({c.track, c.channel, 0})) continue;
    for (const CurveKey& k : c.keys)
      for (bool right : {false, true}) {
        const QPointF h(frame_to_x(right ? k.right_frame : k.left_frame),
                        value_to_y(c.track, c.channel, right ? k.right_value : k.left_value));
        const QPointF key(frame_to_x(k.frame), value_to_y(c.track, c.channel, k.value));
        if ((h - key).manhattanLength() < 2) continue;  // a zero-length handle: the key wins
        const double d = std::hypot(h.x() - pos.x(), h.y() - pos.y());
        if (d < best_d) {
          best_d = d;
          best = HandleRef{{c.track, c.channel, k.frame}, right};
        }
      }
  }
  return best;
}

QRect GraphView::row_rect(int row) const {
  return QRect(0, kRulerHeight + row * kRowHeight - list_scroll_, kListWidth, kRowHeight);
}

QRect GraphView::visibility_box(int row) const {
  const QRect r = row_rect(row);
  const bool header = row >= 0 && row < static_cast<int>(rows_.size()) && !rows_[static_cast<size_t>(row)].channel;
  return QRect(header ? 4 : 18, r.top() + 3, 12, 12);
}

int GraphView::row_at(const QPoint& pos) const {
  if (pos.x() < 0 || pos.x() >= kListWidth || pos.y() < kRulerHeight) return -1;
  const int r = (pos.y() - kRulerHeight + list_scroll_) / kRowHeight;
  return r >= 0 && r < static_cast<int>(rows_.size()) ? r : -1;
}

void GraphView::frame_all() {
  const AnimationClip& clip = doc_->clip();
  double f0 = clip.first_frame, f1 = clip.last_frame;
  double v0 = std::numeric_limits<double>::infinity(), v1 = -v0;
  for (const Curve& c : curves_) {
    if (!curve_shown(c)) continue;
    for (const CurveKey& k : c.keys) {
      f0 = std::min({f0, k.frame, k.left_frame});
      f1 = std::max({f1, k.frame, k.right_frame});
      for (double v : {k.value, k.left_value, k.right_value}) {
        v0 = std::min(v0, display_of(c, v));
        v1 = std::max(v1, display_of(c, v));
      }
    }
  }
  if (!(v1 >= v0)) {  // nothing shown
    v0 = -1;
    v1 = 1;
  }
  if (v1 - v0 < 1e-6 * std::max(1.0, std::abs(v0))) {
    const double m = std::max(0.5, 0.1 * std::abs(v0));
    v0 -= m;
    v1 += m;
  }
  if (f1 - f0 < 1) f1 = f0 + 1;
  const double df = (f1 - f0) * kPadding, dv = (v1 - v0) * kPadding * 1.5;
  set_view_range({f0 - df, f1 + df, v0 - dv, v1 + dv});
}

QSize GraphView::sizeHint() const { return QSize(800, 220); }
QSize GraphView::minimumSizeHint() const { return QSize(kListWidth + 200, kRulerHeight + 4 * kRowHeight); }

void GraphView::resizeEvent(QResizeEvent* e) {
  invalidate_paths();
  QWidget::resizeEvent(e);
}

// ---- the curves as drawn ----------------------------------------------------------------------------------

void GraphView::build_path(Curve& c) const {
  c.line.clear();
  const AnimationTrack& t = doc_->clip().tracks[static_cast<size_t>(c.track)];
  if (c.keys.empty()) return;
  const QRect g = graph_rect();
  const double sx = g.width() / (view_.f1 - view_.f0), sy = g.height() / (view_.v1 - view_.v0);
  const double bottom = g.top() + g.height();
  auto P = [&](double f, double v) { return QPointF(frame_to_x(f), bottom - (display_of(c, v) - view_.v0) * sy); };
  // Samples through the core's evaluation, about one per 3 px (at least 1 step, at most the core's bound).
  auto sampled = [&](QPolygonF& out, double a, double b) {
    const int steps = std::clamp(static_cast<int>((b - a) * sx / 3), 1, 100000);
    for (const CurveSample& s : sample_channel(t, c.channel, a, b, steps)) out << P(s.frame, s.value);
  };
  const bool rotation = c.channel == AnimationChannel::Rotation;
  const double first = c.keys.front().frame, last = c.keys.back().frame;
  const bool cyclic = t.extrapolation == Extrapolation::Cyclic && c.keys.size() >= 2 && last > first;
  const double visible_from = x_to_frame(g.left() - 10), visible_to = x_to_frame(g.right() + 10);

  // The keyed range [first, last]. Position: exactly the segments evaluation uses (cubics for smooth ones).
  // Rotation: the samples taken when the clip changed (Curve::samples), or, zoomed in further than they
  // resolve, the visible part sampled for this view.
  QPolygonF body;
  if (rotation) {
    const double px_per_sample = (last - first) * sx / std::max<double>(1.0, static_cast<double>(c.samples.size()) - 1);
    if (px_per_sample <= 4 || cyclic || c.keys.size() < 2) {
      body.reserve(static_cast<qsizetype>(c.samples.size()));
      for (const CurveSample& s : c.samples) body << P(s.frame, s.value);
    } else {
      body << P(first, c.keys.front().value);
      const double a = std::max(first, visible_from), b = std::min(last, visible_to);
      if (a < b) sampled(body, a, b);
      body << P(last, c.keys.back().value);
    }
  } else {
    body << P(first, c.keys.front().value);
    for (size_t k = 0; k + 1 < c.keys.size(); ++k) {
      const CurveKey& a = c.keys[k];
      const CurveKey& b = c.keys[k + 1];
      if (!cyclic && (b.frame < visible_from || a.frame > visible_to)) {  // off screen: a straight stand-in
        body << P(b.frame, b.value);
        continue;
      }
      switch (a.interpolation) {
        case Interpolation::Smooth:
          add_cubic(body, P(a.frame, a.value), P(a.curve_right_frame, a.curve_right_value),
                    P(b.curve_left_frame, b.curve_left_value), P(b.frame, b.value));
          break;
        case Interpolation::Linear: body << P(b.frame, b.value); break;
        case Interpolation::Constant: body << P(b.frame, a.value) << P(b.frame, b.value); break;
      }
    }
  }

  // Cyclic: the keyed range repeats with the period, so its copies are the body shifted by whole periods
  // (the view's mapping is affine); joined end to start, a seam whose ends differ draws vertical.
  if (cyclic) {
    const double period = last - first;
    const double m0 = std::floor((visible_from - first) / period), m1 = std::ceil((visible_to - first) / period);
    if ((m1 - m0 + 1) * static_cast<double>(body.size()) <= 200000) {
      c.line.reserve(static_cast<qsizetype>((m1 - m0 + 1) * static_cast<double>(body.size())));
      for (double m = m0; m <= m1; ++m) {
        const double dx = m * period * sx;
        for (const QPointF& q : body) c.line << QPointF(q.x() + dx, q.y());
      }
    } else {  // zoomed out over very many periods: sampled over the view
      sampled(c.line, view_.f0, view_.f1);
    }
    return;
  }
  // Constant and linear extrapolation of positions are straight lines; rotations continue as they turn;
  // cyclic with offset (a walk's root motion) repeats shifted, sampled through the core's evaluation.
  const double x0 = std::min(view_.f0, first), x1 = std::max(view_.f1, last);
  const bool offset = t.extrapolation == Extrapolation::CyclicOffset && c.keys.size() >= 2 && last > first;
  if (offset) {
    if (x0 < first) sampled(c.line, x0, first);
    c.line += body;
    if (x1 > last) sampled(c.line, last, x1);
    return;
  }
  if (x0 < first) {
    if (rotation && t.extrapolation == Extrapolation::Linear)
      sampled(c.line, x0, first);
    else
      c.line << P(x0, *t.evaluate_channel(c.channel, x0));
  }
  c.line += body;
  if (x1 > last) {
    if (rotation && t.extrapolation == Extrapolation::Linear)
      sampled(c.line, last, x1);
    else
      c.line << P(x1, *t.evaluate_channel(c.channel, x1));
  }
}

void GraphView::invalidate_paths() {
  for (Curve& c : curves_) c.path_valid = false;
  paths_valid_ = false;
}

void GraphView::rebuild_paths() const {
  if (paths_valid_) return;
  layer_valid_ = false;
  for (Curve& c : curves_) {
    if (c.path_valid) continue;
    if (curve_shown(c))
      build_path(c);
    else
      c.line.clear();
    c.path_valid = true;
  }
  paths_valid_ = true;
}

QPolygonF GraphView::drawn_curve(int track, AnimationChannel c) const {
  rebuild_paths();
  const Curve* cv = curve(track, c);
  return cv ? cv->line : QPolygonF();
}

// ---- GraphEditor ------------------------------------------------------------------------------------------

GraphEditor::GraphEditor(Document* doc, QWidget* parent) : QWidget(parent), view_(new GraphView(doc, this)) {
  setObjectName(QStringLiteral("graphEditor"));
  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(4, 0, 4, 2);
  normalize_ = new QCheckBox(tr("Normalize"), this);
  normalize_->setObjectName(QStringLiteral("graphNormalize"));
  normalize_->setToolTip(tr("Show each curve scaled to -1..1 (the values are not changed)"));
  connect(normalize_, &QCheckBox::toggled, view_, &GraphView::set_normalized);
  connect(view_, &GraphView::normalizedChanged, normalize_, &QCheckBox::setChecked);
  bar->addWidget(normalize_);
  only_selected_ = new QCheckBox(tr("Only Selected"), this);
  only_selected_->setObjectName(QStringLiteral("graphOnlySelected"));
  only_selected_->setToolTip(tr("Show only the selected joint's curves"));
  connect(only_selected_, &QCheckBox::toggled, view_, &GraphView::set_only_selected);
  connect(view_, &GraphView::onlySelectedChanged, only_selected_, &QCheckBox::setChecked);
  bar->addWidget(only_selected_);
  auto* frame = new QToolButton(this);
  frame->setObjectName(QStringLiteral("graphFrameAll"));
  frame->setText(tr("Frame All"));
  frame->setToolTip(tr("Fit the visible curves into the view (Home)"));
  connect(frame, &QToolButton::clicked, view_, &GraphView::frame_all);
  bar->addWidget(frame);
  bar->addStretch(1);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->setSpacing(0);
  lay->addLayout(bar);
  lay->addWidget(view_, 1);
}

}  // namespace zoo::ui
