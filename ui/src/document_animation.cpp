// Document: the animation clip, the current frame and the key edits of the timeline (see document.h).
#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "zoo/error.h"
#include "zoo/ui/commands.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/gait.h"
#include "zoo/ui/document.h"

namespace zoo::ui {

AnimationClip default_clip() {
  AnimationClip c;
  c.fps = 24.0;
  c.first_frame = 0;
  c.last_frame = 47;
  return c;
}

namespace {
QString qs(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

void Document::reset_animation(std::optional<AnimationClip> clip) {
  clip_ = clip ? std::move(*clip) : default_clip();
  frame_ = clip_.first_frame;
  key_selection_.clear();
  current_key_drag_ = 0;
}

int Document::track_of_joint(int joint) const {
  if (!skeleton_ || joint < 0 || joint >= joint_count()) return -1;
  const std::string& name = skeleton_->joint(joint).name;
  for (size_t t = 0; t < clip_.tracks.size(); ++t)
    if (clip_.tracks[t].joint == name) return static_cast<int>(t);
  return -1;
}

int Document::joint_of_track(int track) const {
  if (!skeleton_ || track < 0 || track >= static_cast<int>(clip_.tracks.size())) return -1;
  const std::string& name = clip_.tracks[static_cast<size_t>(track)].joint;
  return name.empty() ? -1 : skeleton_->find(name);
}

HandleTargets Document::posing_targets() const {
  HandleTargets t = targets_;
  for (size_t k = 0; k < clip_.tracks.size(); ++k) {
    const int j = joint_of_track(static_cast<int>(k));
    if (j < 0 || t.count(j)) continue;
    if (auto v = clip_.tracks[k].evaluate(frame_); v && v->allFinite()) t[j] = *v;
  }
  return t;
}

RotationTargets Document::posing_rotations() const {
  RotationTargets r = rotations_;
  for (size_t k = 0; k < clip_.tracks.size(); ++k) {
    const int j = joint_of_track(static_cast<int>(k));
    if (j < 0 || r.count(j)) continue;
    if (auto q = clip_.tracks[k].evaluate_rotation(frame_)) r[j] = *q;
  }
  return r;
}

void Document::evaluate_tracked_targets() {
  for (size_t t = 0; t < clip_.tracks.size(); ++t) {
    const int j = joint_of_track(static_cast<int>(t));
    if (j < 0) continue;
    // Untracked handles stay; tracked non-handles are posed from the clip (posing_targets), not stored here.
    if (targets_.count(j))
      if (auto v = clip_.tracks[t].evaluate(frame_); v && v->allFinite()) targets_[j] = *v;
    if (rotations_.count(j))
      if (auto q = clip_.tracks[t].evaluate_rotation(frame_)) rotations_[j] = *q;
  }
}

void Document::solve_current(bool exact) {
  if (!exact) {
    solve_pose();
    return;
  }
  if (posed_joints_.rows() != joint_count()) posed_joints_.resize(joint_count(), 3);
  if (posed_vertices_.rows() != mesh_.vertex_count()) posed_vertices_ = mesh_.V;
  rig_->set_rotations(rotations_);  // the held ones; the rig bakes the clip's own (as bake() does)
  last_stats_ = rig_->solve_clip_frame(clip_, frame_, targets_, posing_targets(), posed_joints_, posed_vertices_);
  if (!posed_joints_.allFinite()) posed_joints_ = skeleton_ ? skeleton_->positions() : Points(0, 3);
  if (last_stats_.surface_changed && !posed_vertices_.allFinite()) posed_vertices_ = mesh_.V;
  check_view_range();
}

void Document::pose_frame(bool exact) {
  evaluate_tracked_targets();
  // Scrubbing and playback warm-start like a drag (the interactive path); the exact pose starts from rest.
  const int saved_drag = current_drag_;
  if (!exact && current_drag_ == 0) current_drag_ = -1;  // solve_pose() asks for the interactive solve
  solve_current(exact);
  current_drag_ = saved_drag;
  Q_EMIT changed({DocumentChange::Pose, last_stats_.surface_changed, -1});
}

void Document::set_current_frame(int frame, bool exact) {
  frame = std::clamp(frame, clip_.first_frame, clip_.last_frame);
  const bool moved = frame != frame_;
  if (moved && current_drag_ == 0 && !unkeyed_tracks().empty()) {
    // The pose made here was not keyed: the clip poses the new frame, and undo brings the pose back.
    undo_->push(make_leave_unkeyed_pose(this, frame_, frame, exact));
    return;
  }
  frame_ = frame;
  if (moved) Q_EMIT currentFrameChanged(frame_);
  pose_frame(exact);
}

std::optional<int> Document::adjacent_key_frame(bool next) const {
  const int own = track_of_joint(selected_);
  std::optional<int> best;
  for (size_t t = 0; t < clip_.tracks.size(); ++t) {
    if (own >= 0 && static_cast<int>(t) != own) continue;
    for (const AnimationKey& k : clip_.tracks[t].keys) {
      const int f = next ? static_cast<int>(std::ceil(k.frame)) : static_cast<int>(std::floor(k.frame));
      if (next ? f > frame_ : f < frame_)
        if (!best || (next ? f < *best : f > *best)) best = f;
    }
  }
  return best;
}

// ---- edits -----------------------------------------------------------------------------------------------

void Document::change_clip(AnimationClip clip, const QString& text, int merge_key) {
  clip.validate();  // throws InvalidInput naming the fault; nothing pushed
  undo_->push(new ChangeClip(this, text, std::move(clip), merge_key));
}

bool Document::apply_gait(const GaitOptions& options, GaitReport* report, QString* error, int merge_key) {
  try {
    if (!skeleton_ || skeleton_->bone_count() == 0)
      throw InvalidInput("a gait needs a skeleton with legs: make or import one first (Skeleton menu)");
    GaitOptions o = options;
    o.metres_per_unit = project_ ? project_->metres_per_unit : 1.0;
    o.first_frame = clip_.first_frame;
    const BodyPlan plan = identify_body_plan(*skeleton_, up_direction());
    GaitReport rep;
    AnimationClip clip = generate_gait(*skeleton_, plan, o, &rep);
    const QString text = tr("Generate %1").arg(QString::fromLatin1(gait_pattern(o.gait).name));
    // Control points the gait does not key would pin the body while it walks: they go (as in the CLI).
    if (!targets_.empty()) change_handle_targets({}, text, merge_key);
    change_clip(std::move(clip), text, merge_key);
    set_current_frame(clip_.first_frame, true);
    if (report) *report = std::move(rep);
    return true;
  } catch (const InvalidInput& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool Document::set_clip_timing(double fps, int first_frame, int last_frame, int merge_key) {
  if (!(fps > 0) || !std::isfinite(fps)) {
    Q_EMIT message(tr("The frame rate must be a positive number (got %1).").arg(fps));
    return false;
  }
  if (first_frame > last_frame) {
    Q_EMIT message(tr("The first frame (%1) must not be after the last frame (%2).").arg(first_frame).arg(last_frame));
    return false;
  }
  if (fps == clip_.fps && first_frame == clip_.first_frame && last_frame == clip_.last_frame) return false;
  AnimationClip c = clip_;
  c.fps = fps;
  c.first_frame = first_frame;
  c.last_frame = last_frame;
  const QString text = fps != clip_.fps ? tr("Set frame rate to %1 fps").arg(fps)
                                        : tr("Set frame range to %1–%2").arg(first_frame).arg(last_frame);
  change_clip(std::move(c), text, merge_key);
  return true;
}

bool Document::insert_key(bool all_handles) {
  std::set<int> joints;
  if (all_handles) {
    for (const auto& kv : targets_) joints.insert(kv.first);
    for (const auto& kv : rotations_) joints.insert(kv.first);
    if (joints.empty()) {
      Q_EMIT message(tr("There are no control points to key: make some with C first."));
      return false;
    }
  } else {
    if (selected_ < 0 || selected_ >= joint_count()) {
      Q_EMIT message(tr("Select a control point first, then press I to key it (Shift+I keys all of them)."));
      return false;
    }
    if (!is_handle(selected_) && !has_rotation(selected_)) {
      Q_EMIT message(tr("Joint '%1' is not a control point: press C first (or rotate it), then I to key it.")
                         .arg(qs(skeleton_->joint(selected_).name)));
      return false;
    }
    joints.insert(selected_);
  }
  AnimationClip c = clip_;
  KeySelection sel;
  for (int j : joints) sel.insert({key_joint(c, j), static_cast<double>(frame_)});
  const QString text = joints.size() == 1
                           ? tr("Key '%1' at frame %2").arg(qs(skeleton_->joint(*joints.begin()).name)).arg(frame_)
                           : tr("Key %1 control points at frame %2").arg(joints.size()).arg(frame_);
  change_clip(std::move(c), text);
  set_selected_keys(std::move(sel));
  return true;
}

int Document::delete_selected_keys() {
  if (key_selection_.empty()) {
    Q_EMIT message(tr("Select keys in the timeline first (click a diamond), then press Delete."));
    return 0;
  }
  AnimationClip c = clip_;
  int removed = 0;
  for (const KeyRef& r : key_selection_) {
    if (r.track < 0 || r.track >= static_cast<int>(c.tracks.size())) continue;
    auto& keys = c.tracks[static_cast<size_t>(r.track)].keys;
    const auto before = keys.size();
    std::erase_if(keys, [&](const AnimationKey& k) { return k.frame == r.frame; });
    removed += static_cast<int>(before - keys.size());
  }
  if (removed == 0) return 0;
  // Empty tracks stay (a track without keys leaves its handle alone), so track indices do not shift.
  change_clip(std::move(c), removed == 1 ? tr("Delete key") : tr("Delete %1 keys").arg(removed));
  set_selected_keys({});
  return removed;
}

int Document::begin_key_drag() {
  current_key_drag_ = next_drag_key_++;
  return current_key_drag_;
}

void Document::end_key_drag() {
  current_key_drag_ = 0;
  pose_frame(true);
}

bool Document::move_selected_keys(int delta, int merge_key) {
  if (key_selection_.empty() || delta == 0) return false;
  AnimationClip c = clip_;
  KeySelection moved;
  for (size_t t = 0; t < c.tracks.size(); ++t) {
    auto& keys = c.tracks[t].keys;
    bool any = false;
    for (AnimationKey& k : keys) {
      if (!key_selection_.count({static_cast<int>(t), k.frame})) continue;
      any = true;
      const double to = k.frame + delta;
      for (const AnimationKey& other : keys)
        if (other.frame == to && !key_selection_.count({static_cast<int>(t), other.frame})) {
          Q_EMIT message(
              tr("Cannot move the keys: %1 already has a key at frame %2.").arg(qs(c.tracks[t].label())).arg(to));
          return false;
        }
    }
    if (!any) continue;
    for (AnimationKey& k : keys)
      if (key_selection_.count({static_cast<int>(t), k.frame})) {
        k.frame += delta;
        moved.insert({static_cast<int>(t), k.frame});
      }
    std::sort(keys.begin(), keys.end(), [](const AnimationKey& a, const AnimationKey& b) { return a.frame < b.frame; });
  }
  if (moved.empty()) return false;
  change_clip(std::move(c), moved.size() == 1 ? tr("Move key") : tr("Move %1 keys").arg(moved.size()), merge_key);
  set_selected_keys(std::move(moved));
  return true;
}

int Document::copy_selected_keys() {
  std::vector<CopiedKey> copied;
  double earliest = 0;
  for (const KeyRef& r : key_selection_) {
    if (r.track < 0 || r.track >= static_cast<int>(clip_.tracks.size())) continue;
    const AnimationTrack& t = clip_.tracks[static_cast<size_t>(r.track)];
    if (t.joint.empty()) continue;  // pseudo-vertex tracks are not edited here
    for (const AnimationKey& k : t.keys)
      if (k.frame == r.frame) {
        if (copied.empty() || k.frame < earliest) earliest = k.frame;
        copied.push_back({t.joint, k.frame, k});
      }
  }
  if (copied.empty()) {
    Q_EMIT message(tr("Select keys in the timeline first, then Ctrl+C copies them."));
    return 0;
  }
  for (CopiedKey& k : copied) k.offset -= earliest;
  clipboard_ = std::move(copied);
  Q_EMIT message(tr("Copied %1 key(s): Ctrl+V pastes them at the current frame.").arg(clipboard_.size()));
  return static_cast<int>(clipboard_.size());
}

bool Document::paste_keys() {
  if (clipboard_.empty()) {
    Q_EMIT message(tr("Nothing to paste: select keys and press Ctrl+C first."));
    return false;
  }
  AnimationClip c = clip_;
  std::vector<std::pair<std::string, double>> pasted;
  for (const CopiedKey& ck : clipboard_) {
    if (!skeleton_ || skeleton_->find(ck.joint) < 0) continue;  // copied from a joint that is gone
    AnimationTrack* t = c.find_joint(ck.joint);
    if (!t) {
      c.tracks.push_back(AnimationTrack{ck.joint, -1, {}});
      t = &c.tracks.back();
    }
    AnimationKey k = ck.key;
    k.frame = frame_ + ck.offset;
    t->set_key(k);
    pasted.emplace_back(ck.joint, k.frame);
  }
  if (pasted.empty()) {
    Q_EMIT message(tr("The copied keys belong to joints this skeleton does not have."));
    return false;
  }
  change_clip(std::move(c), tr("Paste %1 key(s) at frame %2").arg(pasted.size()).arg(frame_));
  KeySelection sel;
  for (const auto& [joint, f] : pasted)
    for (size_t t = 0; t < clip_.tracks.size(); ++t)
      if (clip_.tracks[t].joint == joint) sel.insert({static_cast<int>(t), f});
  set_selected_keys(std::move(sel));
  return true;
}

bool Document::set_selected_keys_interpolation(Interpolation interpolation) {
  AnimationClip c = clip_;
  int changed = 0;
  for (const KeyRef& r : key_selection_) {
    if (r.track < 0 || r.track >= static_cast<int>(c.tracks.size())) continue;
    for (AnimationKey& k : c.tracks[static_cast<size_t>(r.track)].keys)
      if (k.frame == r.frame && k.interpolation != interpolation) {
        k.interpolation = interpolation;
        ++changed;
      }
  }
  if (changed == 0) {
    if (key_selection_.empty()) Q_EMIT message(tr("Select keys in the timeline first."));
    return false;
  }
  change_clip(std::move(c),
              tr("Set %1 key(s) to %2").arg(changed).arg(QLatin1String(interpolation_name(interpolation))));
  return true;
}

void Document::set_selected_keys(KeySelection keys) {
  // Only keys that exist.
  KeySelection valid;
  for (const KeyRef& r : keys) {
    if (r.track < 0 || r.track >= static_cast<int>(clip_.tracks.size())) continue;
    for (const AnimationKey& k : clip_.tracks[static_cast<size_t>(r.track)].keys)
      if (k.frame == r.frame) valid.insert(r);
  }
  if (valid == key_selection_) return;
  key_selection_ = std::move(valid);
  Q_EMIT keySelectionChanged();
}

// ---- raw writer (ChangeClip only) --------------------------------------------------------------------------

void Document::apply_clip(const AnimationClip& clip) {
  clip_ = clip;
  ++pose_data_generation_;
  const int clamped = std::clamp(frame_, clip_.first_frame, clip_.last_frame);
  const bool frame_moved = clamped != frame_;
  frame_ = clamped;
  // Selected keys that no longer exist (undo of an insert, a move) drop out of the selection.
  set_selected_keys(key_selection_);
  Q_EMIT changed({DocumentChange::Clip, false, -1});
  if (frame_moved) Q_EMIT currentFrameChanged(frame_);
  // The pose follows the clip: exact unless a key drag is running (that one poses exactly when it ends).
  pose_frame(current_key_drag_ == 0);
}

}  // namespace zoo::ui
