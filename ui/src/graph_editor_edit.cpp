// The graph editor's interaction (graph_editor.h): mouse, keys, menus, and the edits, each one undo step
// through Document::change_clip (a drag's moves merged under the key Document::begin_key_drag hands out).
#include <QActionGroup>
#include <QContextMenuEvent>
#include <QCursor>
#include <QGuiApplication>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "zoo/error.h"
#include "zoo/ui/graph_editor.h"

namespace zoo::ui {

namespace {

/// The selected keys of one track: position keys (by index, with the selected coordinates) and rotation keys.
struct TrackSelection {
  std::map<size_t, std::array<bool, 3>> position;
  std::vector<size_t> rotation;
  bool empty() const { return position.empty() && rotation.empty(); }
};

template <class Keys>
std::optional<size_t> index_of(const Keys& keys, double frame) {
  auto it = std::lower_bound(keys.begin(), keys.end(), frame, [](const auto& a, double f) { return a.frame < f; });
  if (it == keys.end() || it->frame != frame) return std::nullopt;
  return static_cast<size_t>(it - keys.begin());
}

/// The selection grouped by track, as indices into `clip` (keys that `clip` lacks are left out).
std::map<int, TrackSelection> by_track(const AnimationClip& clip, const GraphKeySelection& sel) {
  std::map<int, TrackSelection> out;
  for (const GraphKey& k : sel) {
    if (k.track < 0 || k.track >= static_cast<int>(clip.tracks.size())) continue;
    const AnimationTrack& t = clip.tracks[static_cast<size_t>(k.track)];
    if (k.channel == AnimationChannel::Rotation) {
      if (auto i = index_of(t.rotation_keys, k.frame)) out[k.track].rotation.push_back(*i);
    } else if (auto i = index_of(t.keys, k.frame)) {
      auto [it, fresh] = out[k.track].position.try_emplace(*i, std::array<bool, 3>{false, false, false});
      it->second[static_cast<size_t>(k.channel)] = true;
    }
  }
  return out;
}

/// Sorts keys by frame; false when two share a frame (a moved key landed on another).
template <class Keys>
bool sort_keys(Keys& keys) {
  std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
  for (size_t i = 1; i < keys.size(); ++i)
    if (!(keys[i].frame > keys[i - 1].frame)) return false;
  return true;
}

/// The rotation with the angle of `q` changed by `delta_degrees` (clamped to 0..180°), about q's axis; a
/// rotation without an axis (identity) takes `fallback_axis`.
Eigen::Quaterniond with_angle(const Eigen::Quaterniond& q, double delta_degrees, const Vec3& fallback_axis) {
  const Eigen::AngleAxisd aa(q.normalized());
  const double deg = std::clamp(aa.angle() * 180.0 / std::numbers::pi + delta_degrees, 0.0, 180.0);
  const Vec3 axis = aa.angle() > 1e-9 ? Vec3(aa.axis()) : fallback_axis;
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, axis.normalized()));
}

Vec3 neighbour_axis(const AnimationTrack& t, size_t k, const Vec3& up) {
  for (size_t d = 1; d < t.rotation_keys.size(); ++d)
    for (size_t j : {k - d, k + d}) {  // wraps to a huge index below 0: skipped by the bound
      if (j >= t.rotation_keys.size()) continue;
      const Eigen::AngleAxisd aa(t.rotation_keys[j].rotation);
      if (aa.angle() > 1e-9) return aa.axis();
    }
  return up;
}

}  // namespace

bool GraphView::commit(AnimationClip clip, const QString& text, int merge_key) {
  try {
    doc_->change_clip(std::move(clip), text, merge_key);
    return true;
  } catch (const Error& e) {
    Q_EMIT doc_->message(QString::fromStdString(e.what()));
    return false;
  }
}

// ---- edits ------------------------------------------------------------------------------------------------

bool GraphView::set_selected_handle_type(HandleType type) {
  AnimationClip c = doc_->clip();
  int n = 0;
  for (const auto& [track, ts] : by_track(c, selection_))
    for (const auto& [key, coords] : ts.position)
      for (int coord = 0; coord < 3; ++coord)
        if (coords[static_cast<size_t>(coord)]) {
          c.tracks[static_cast<size_t>(track)].set_handle_type(key, coord, type);
          ++n;
        }
  if (n == 0) {
    Q_EMIT doc_->message(tr("Select keys of x, y or z curves first (rotation keys have no handles)."));
    return false;
  }
  return commit(std::move(c), tr("Set handle type to %1").arg(QString::fromLatin1(handle_type_name(type))));
}

bool GraphView::set_selected_interpolation(Interpolation interpolation) {
  AnimationClip c = doc_->clip();
  const auto sel = by_track(c, selection_);
  if (sel.empty()) {
    Q_EMIT doc_->message(tr("Select keys in the graph first (click a key)."));
    return false;
  }
  for (const auto& [track, ts] : sel) {
    AnimationTrack& t = c.tracks[static_cast<size_t>(track)];
    for (const auto& kv : ts.position) t.keys[kv.first].interpolation = interpolation;
    for (size_t k : ts.rotation) t.rotation_keys[k].interpolation = interpolation;
  }
  return commit(std::move(c),
                tr("Set interpolation to %1").arg(QString::fromLatin1(interpolation_name(interpolation))));
}

bool GraphView::set_extrapolation(Extrapolation extrapolation) {
  AnimationClip c = doc_->clip();
  std::vector<int> tracks;
  if (menu_track_ >= 0) {
    tracks.push_back(menu_track_);
  } else {
    for (const auto& kv : by_track(c, selection_)) tracks.push_back(kv.first);
    if (tracks.empty() && doc_->selected_joint() >= 0 && doc_->track_of_joint(doc_->selected_joint()) >= 0)
      tracks.push_back(doc_->track_of_joint(doc_->selected_joint()));
  }
  if (tracks.empty()) {
    Q_EMIT doc_->message(tr("Select keys (or a joint with keys) first: extrapolation is set per track."));
    return false;
  }
  bool changed = false, seam = false;
  for (int t : tracks) {
    AnimationTrack& track = c.tracks[static_cast<size_t>(t)];
    changed = changed || track.extrapolation != extrapolation;
    track.extrapolation = extrapolation;
    if (extrapolation == Extrapolation::Cyclic && track.keys.size() >= 2 &&
        track.keys.front().position != track.keys.back().position)
      seam = true;
  }
  if (!changed) return false;
  if (!commit(std::move(c), tr("Set extrapolation to %1").arg(QString::fromLatin1(extrapolation_name(extrapolation)))))
    return false;
  if (seam)
    Q_EMIT doc_->message(
        tr("Cyclic: the last key differs from the first, so the loop jumps there. Key the first "
           "pose again at the last frame for a seamless cycle."));
  return true;
}

bool GraphView::delete_selected_keys() {
  AnimationClip c = doc_->clip();
  int removed = 0;
  for (const auto& [track, ts] : by_track(c, selection_)) {
    AnimationTrack& t = c.tracks[static_cast<size_t>(track)];
    std::vector<bool> drop(t.keys.size(), false), drop_rot(t.rotation_keys.size(), false);
    for (const auto& kv : ts.position) drop[kv.first] = true;
    for (size_t k : ts.rotation) drop_rot[k] = true;
    size_t i = 0, j = 0;
    std::erase_if(t.keys, [&](const AnimationKey&) { return drop[i++]; });
    std::erase_if(t.rotation_keys, [&](const RotationKey&) { return drop_rot[j++]; });
    removed += static_cast<int>(ts.position.size() + ts.rotation.size());
  }
  if (removed == 0) {
    Q_EMIT doc_->message(tr("Select keys in the graph first (click a key), then press Delete."));
    return false;
  }
  // Empty tracks stay (as in the dope sheet), so track indices do not shift.
  selection_.clear();
  return commit(std::move(c), removed == 1 ? tr("Delete key") : tr("Delete %1 keys").arg(removed));
}

// ---- menus ------------------------------------------------------------------------------------------------

void GraphView::fill_handle_type_menu(QMenu& menu) {
  menu.setTitle(tr("&Handle Type"));
  bool any = false;
  for (const GraphKey& k : selection_) any = any || k.channel != AnimationChannel::Rotation;
  const std::pair<HandleType, QString> types[] = {{HandleType::Free, tr("&Free")},
                                                  {HandleType::Vector, tr("&Vector")},
                                                  {HandleType::Aligned, tr("&Aligned")},
                                                  {HandleType::Auto, tr("Au&tomatic")},
                                                  {HandleType::AutoClamped, tr("Auto &Clamped")}};
  for (const auto& [type, text] : types) {
    QAction* a = menu.addAction(text, this, [this, type = type] { set_selected_handle_type(type); });
    a->setObjectName(QStringLiteral("graphHandle_%1").arg(QString::fromLatin1(handle_type_name(type))));
    a->setEnabled(any);
  }
}

void GraphView::fill_interpolation_menu(QMenu& menu) {
  menu.setTitle(tr("&Interpolation"));
  const std::pair<Interpolation, QString> modes[] = {{Interpolation::Constant, tr("&Constant (step)")},
                                                     {Interpolation::Linear, tr("&Linear")},
                                                     {Interpolation::Smooth, tr("&Bézier (smooth)")}};
  for (const auto& [mode, text] : modes) {
    QAction* a = menu.addAction(text, this, [this, mode = mode] { set_selected_interpolation(mode); });
    a->setObjectName(QStringLiteral("graphInterpolation_%1").arg(QString::fromLatin1(interpolation_name(mode))));
    a->setEnabled(!selection_.empty());
  }
}

void GraphView::fill_extrapolation_menu(QMenu& menu) {
  menu.setTitle(tr("&Extrapolation"));
  // The current mode is checked when every affected track has it.
  std::optional<Extrapolation> current;
  bool mixed = false;
  auto see = [&](int t) {
    const Extrapolation e = doc_->clip().tracks[static_cast<size_t>(t)].extrapolation;
    if (current && *current != e) mixed = true;
    current = e;
  };
  if (menu_track_ >= 0)
    see(menu_track_);
  else
    for (const GraphKey& k : selection_) see(k.track);
  const std::pair<Extrapolation, QString> modes[] = {
      {Extrapolation::Constant, tr("&Constant Extrapolation")},
      {Extrapolation::Linear, tr("&Linear Extrapolation")},
      {Extrapolation::Cyclic, tr("C&yclic (Repeat the Keys)")},
      {Extrapolation::CyclicOffset, tr("Cyclic with &Offset (Repeat, Shifted: Root Motion)")}};
  auto* group = new QActionGroup(&menu);
  for (const auto& [mode, text] : modes) {
    const int track = menu_track_;
    QAction* a = menu.addAction(text, this, [this, mode = mode, track] {
      menu_track_ = track;  // the menu's target, also when triggered after the menu closed
      set_extrapolation(mode);
      menu_track_ = -1;
    });
    a->setObjectName(QStringLiteral("graphExtrapolation_%1").arg(QString::fromLatin1(extrapolation_name(mode))));
    a->setCheckable(true);
    a->setChecked(current && !mixed && *current == mode);
    group->addAction(a);
  }
}

void GraphView::show_menu(void (GraphView::*fill)(QMenu&), const QPoint& global) {
  QMenu menu(this);
  menu.setObjectName(QStringLiteral("graphMenu"));
  (this->*fill)(menu);
  menu.exec(global);
}

void GraphView::contextMenuEvent(QContextMenuEvent* e) {
  if (e->pos().x() < kListWidth) {  // a track's row: its extrapolation
    const int r = row_at(e->pos());
    if (r < 0) return;
    menu_track_ = rows_[static_cast<size_t>(r)].track;
    show_menu(&GraphView::fill_extrapolation_menu, e->globalPos());
    menu_track_ = -1;
    return;
  }
  if (auto k = key_at(e->pos()); k && !selection_.count(*k)) set_selection({*k});
  QMenu menu(this);
  menu.setObjectName(QStringLiteral("graphMenu"));
  QMenu* handles = menu.addMenu(QString());
  fill_handle_type_menu(*handles);
  QMenu* interp = menu.addMenu(QString());
  fill_interpolation_menu(*interp);
  QMenu* extra = menu.addMenu(QString());
  fill_extrapolation_menu(*extra);
  menu.addSeparator();
  menu.addAction(tr("&Frame All"), QKeySequence(Qt::Key_Home), this, [this] { frame_all(); });
  QAction* norm = menu.addAction(tr("&Normalize"), this, [this](bool on) { set_normalized(on); });
  norm->setCheckable(true);
  norm->setChecked(normalized_);
  menu.addSeparator();
  menu.addAction(tr("&Delete Keys"), QKeySequence::Delete, this, [this] { delete_selected_keys(); })
      ->setEnabled(!selection_.empty());
  menu.exec(e->globalPos());
}

// ---- keys -------------------------------------------------------------------------------------------------

namespace {

enum class GraphKeyAction { None, HandleType, Interpolation, Extrapolation, FrameAll, SelectAll, SelectNone, Delete };

GraphKeyAction action_of(const QKeyEvent* k) {
  const auto mods = k->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier);
  switch (k->key()) {
    case Qt::Key_V: return mods == Qt::NoModifier ? GraphKeyAction::HandleType : GraphKeyAction::None;
    case Qt::Key_T: return mods == Qt::NoModifier ? GraphKeyAction::Interpolation : GraphKeyAction::None;
    case Qt::Key_E: return mods == Qt::ShiftModifier ? GraphKeyAction::Extrapolation : GraphKeyAction::None;
    case Qt::Key_Home: return mods == Qt::NoModifier ? GraphKeyAction::FrameAll : GraphKeyAction::None;
    case Qt::Key_A:
      return mods == Qt::NoModifier    ? GraphKeyAction::SelectAll
             : mods == Qt::AltModifier ? GraphKeyAction::SelectNone
                                       : GraphKeyAction::None;
    case Qt::Key_Delete:
    case Qt::Key_Backspace: return mods == Qt::NoModifier ? GraphKeyAction::Delete : GraphKeyAction::None;
    default: return GraphKeyAction::None;
  }
}

}  // namespace

bool GraphView::event(QEvent* e) {
  // The graph's keys win over the window's shortcuts while it has focus (T, Shift+E and Delete are
  // viewport keys too).
  if (e->type() == QEvent::ShortcutOverride && action_of(static_cast<QKeyEvent*>(e)) != GraphKeyAction::None) {
    e->accept();
    return true;
  }
  return QWidget::event(e);
}

void GraphView::keyPressEvent(QKeyEvent* e) {
  const QPoint cursor =
      rect().contains(mapFromGlobal(QCursor::pos())) ? QCursor::pos() : mapToGlobal(graph_rect().center());
  switch (action_of(e)) {
    case GraphKeyAction::HandleType: show_menu(&GraphView::fill_handle_type_menu, cursor); break;
    case GraphKeyAction::Interpolation: show_menu(&GraphView::fill_interpolation_menu, cursor); break;
    case GraphKeyAction::Extrapolation: show_menu(&GraphView::fill_extrapolation_menu, cursor); break;
    case GraphKeyAction::FrameAll: frame_all(); break;
    case GraphKeyAction::SelectAll: select_all(true); break;
    case GraphKeyAction::SelectNone: select_all(false); break;
    case GraphKeyAction::Delete: delete_selected_keys(); break;
    case GraphKeyAction::None: QWidget::keyPressEvent(e); return;
  }
  e->accept();
}

// ---- mouse ------------------------------------------------------------------------------------------------

void GraphView::scrub_to(double x) {
  doc_->set_current_frame(static_cast<int>(std::lround(x_to_frame(x))), /*exact=*/false);
}

void GraphView::list_press(const QPoint& pos) {
  const int r = row_at(pos);
  if (r < 0) return;
  const Row row = rows_[static_cast<size_t>(r)];
  if (visibility_box(r).contains(pos)) {
    if (row.channel) {
      set_channel_visible(row.track, *row.channel, !channel_visible(row.track, *row.channel));
    } else {  // a track's box: all its channels (all shown → all hidden, else all shown)
      bool all = true;
      for (const Row& o : rows_)
        if (o.track == row.track && o.channel) all = all && channel_visible(o.track, *o.channel);
      for (const Row& o : rows_)
        if (o.track == row.track && o.channel) set_channel_visible(o.track, *o.channel, !all);
    }
    return;
  }
  if (!row.channel) {
    if (const int j = doc_->joint_of_track(row.track); j >= 0) doc_->set_selected_joint(j);
    return;
  }
  if (!channel_visible(row.track, *row.channel)) return;
  GraphKeySelection s;  // a channel's name: its keys (Shift: added)
  if (QGuiApplication::keyboardModifiers() & Qt::ShiftModifier) s = selection_;
  if (const Curve* c = curve(row.track, *row.channel))
    for (const CurveKey& k : c->keys) s.insert({row.track, *row.channel, k.frame});
  set_selection(std::move(s));
}

void GraphView::mousePressEvent(QMouseEvent* e) {
  setFocus(Qt::MouseFocusReason);
  const QPoint pos = e->position().toPoint();
  press_pos_ = pos;
  if (e->button() == Qt::MiddleButton) {
    drag_ = Drag::Pan;
    drag_view_ = view_;
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  const bool shift = e->modifiers() & Qt::ShiftModifier;
  if (pos.x() < kListWidth) {
    list_press(pos);
    return;
  }
  if (pos.y() < kRulerHeight) {  // the ruler: move the playhead
    drag_ = Drag::Scrub;
    scrub_to(pos.x());
    return;
  }
  drag_merge_key_ = 0;
  drag_clip_ = doc_->clip();
  if (auto h = handle_at(pos); h && !shift) {
    drag_ = Drag::Handle;
    drag_handle_ = *h;
    return;
  }
  if (auto k = key_at(pos)) {
    if (shift) {
      if (!selection_.erase(*k)) selection_.insert(*k);
      update();
      return;
    }
    if (!selection_.count(*k)) set_selection({*k});
    drag_ = Drag::Keys;
    drag_selection_ = selection_;
    if (const int j = doc_->joint_of_track(k->track); j >= 0) doc_->set_selected_joint(j);
    return;
  }
  if (std::abs(pos.x() - frame_to_x(doc_->current_frame())) <= 3) {  // the playhead line
    drag_ = Drag::Scrub;
    return;
  }
  drag_ = Drag::Band;
  band_additive_ = shift;
  drag_selection_ = shift ? selection_ : GraphKeySelection{};
  band_ = QRect(pos, pos);
  if (!shift) selection_.clear();
  update();
}

void GraphView::drag_keys(const QPoint& pos, bool snap) {
  double df = x_to_frame(pos.x()) - x_to_frame(press_pos_.x());
  if (snap) df = std::round(df);
  const double dd = (view_.v1 - view_.v0) * (press_pos_.y() - pos.y()) / graph_rect().height();  // displayed
  AnimationClip c = drag_clip_;
  GraphKeySelection moved;
  for (const auto& [track, ts] : by_track(drag_clip_, drag_selection_)) {
    AnimationTrack& t = c.tracks[static_cast<size_t>(track)];
    // The value change of a channel (its normalisation as displayed). `tr`: clang 14 cannot capture a binding.
    auto dv = [&, tr = track](AnimationChannel ch) {
      const Curve* cv = curve(tr, ch);
      return cv ? value_of(*cv, dd) - value_of(*cv, 0.0) : dd;
    };
    for (const auto& [k, coords] : ts.position) {
      t.keys[k].frame += df;
      for (int i = 0; i < 3; ++i)
        if (coords[static_cast<size_t>(i)]) t.keys[k].position[i] += dv(static_cast<AnimationChannel>(i));
    }
    const double dr = dv(AnimationChannel::Rotation);
    for (size_t k : ts.rotation) {
      RotationKey& r = t.rotation_keys[k];
      r.frame += df;
      r.rotation = with_angle(r.rotation, dr,
                              neighbour_axis(drag_clip_.tracks[static_cast<size_t>(track)], k, doc_->up_direction()));
    }
    if (!sort_keys(t.keys) || !sort_keys(t.rotation_keys)) return;  // onto another key: this step is refused
  }
  for (const GraphKey& k : drag_selection_) moved.insert({k.track, k.channel, k.frame + df});
  if (c == doc_->clip()) return;
  if (drag_merge_key_ == 0) drag_merge_key_ = doc_->begin_key_drag();
  const GraphKeySelection before = selection_;
  selection_ = moved;  // before the clip changes, so the new keys stay selected
  if (!commit(std::move(c), tr("Move keys"), drag_merge_key_)) selection_ = before;
}

void GraphView::drag_handle(const QPoint& pos) {
  const GraphKey& k = drag_handle_.key;
  AnimationClip c = drag_clip_;
  if (k.track < 0 || k.track >= static_cast<int>(c.tracks.size())) return;
  AnimationTrack& t = c.tracks[static_cast<size_t>(k.track)];
  const auto i = index_of(t.keys, k.frame);
  if (!i || k.channel == AnimationChannel::Rotation) return;
  const int coord = static_cast<int>(k.channel);
  const Eigen::Vector2d offset(x_to_frame(pos.x()) - k.frame,
                               y_to_value(k.track, k.channel, pos.y()) - t.keys[*i].position[coord]);
  if (!offset.allFinite()) return;
  t.set_handle(*i, coord, drag_handle_.right, offset);
  if (c == doc_->clip()) return;
  if (drag_merge_key_ == 0) drag_merge_key_ = doc_->begin_key_drag();
  commit(std::move(c), tr("Move handle"), drag_merge_key_);
}

void GraphView::mouseMoveEvent(QMouseEvent* e) {
  const QPoint pos = e->position().toPoint();
  switch (drag_) {
    case Drag::Scrub: scrub_to(pos.x()); break;
    case Drag::Pan: {
      const QRect g = graph_rect();
      const double df = (pos.x() - press_pos_.x()) * (drag_view_.f1 - drag_view_.f0) / g.width();
      const double dv = (pos.y() - press_pos_.y()) * (drag_view_.v1 - drag_view_.v0) / g.height();
      set_view_range({drag_view_.f0 - df, drag_view_.f1 - df, drag_view_.v0 + dv, drag_view_.v1 + dv});
      break;
    }
    case Drag::Keys: drag_keys(pos, !(e->modifiers() & Qt::ControlModifier)); break;
    case Drag::Handle: drag_handle(pos); break;
    case Drag::Band: {
      band_ = QRect(press_pos_, pos).normalized();
      GraphKeySelection s = band_additive_ ? drag_selection_ : GraphKeySelection{};
      const QRect hit = band_.adjusted(-3, -3, 3, 3);
      for (const Curve& c : curves_) {
        if (!curve_shown(c)) continue;
        for (const CurveKey& k : c.keys)
          if (hit.contains(QPointF(frame_to_x(k.frame), value_to_y(c.track, c.channel, k.value)).toPoint()))
            s.insert({c.track, c.channel, k.frame});
      }
      selection_ = std::move(s);
      update();
      break;
    }
    case Drag::None: break;
  }
}

void GraphView::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton && e->button() != Qt::MiddleButton) return;
  const Drag was = drag_;
  drag_ = Drag::None;
  switch (was) {
    case Drag::Scrub: doc_->pose_current_frame_exactly(); break;  // at rest: the frame as bake() poses it
    case Drag::Keys:
    case Drag::Handle:
      if (drag_merge_key_ != 0) doc_->end_key_drag();
      drag_merge_key_ = 0;
      drag_clip_ = AnimationClip{};
      built_from_.clear();  // every curve anew: the normalisation, frozen during the drag, follows the values
      rebuild();
      break;
    case Drag::Band:
    case Drag::Pan:
    case Drag::None: update(); break;
  }
}

void GraphView::zoom(double factor_frames, double factor_values, const QPointF& about) {
  const QRect g = graph_rect();
  const double f = x_to_frame(about.x());
  const double d = view_.v0 + (g.top() + g.height() - about.y()) * (view_.v1 - view_.v0) / g.height();
  ViewRange r = view_;
  if (factor_frames != 1.0) r = {f - (f - view_.f0) * factor_frames, f + (view_.f1 - f) * factor_frames, r.v0, r.v1};
  if (factor_values != 1.0) r = {r.f0, r.f1, d - (d - view_.v0) * factor_values, d + (view_.v1 - d) * factor_values};
  set_view_range(r);
}

void GraphView::wheelEvent(QWheelEvent* e) {
  const double steps = e->angleDelta().y() / 120.0;
  if (e->position().x() < kListWidth) {  // the channel list scrolls
    const int content = static_cast<int>(rows_.size()) * kRowHeight, shown = height() - kRulerHeight;
    list_scroll_ = std::clamp(list_scroll_ - static_cast<int>(std::lround(steps * 3 * kRowHeight)), 0,
                              std::max(0, content - shown));
    update();
    e->accept();
    return;
  }
  const double factor = std::pow(0.85, steps);  // wheel forward zooms in
  if (e->modifiers() & Qt::ControlModifier)
    zoom(1.0, factor, e->position());
  else
    zoom(factor, 1.0, e->position());
  e->accept();
}

}  // namespace zoo::ui
