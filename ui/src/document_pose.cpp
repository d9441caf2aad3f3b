// Document: posing beyond positions — rotation handles, pose gestures (one undo step each), auto-key and the
// unkeyed-pose marking, and the pose tools (copy / paste / paste mirrored / reset / select mirror). See
// document.h.
#include <QCoreApplication>
#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "zoo/error.h"
#include "zoo/ui/commands.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/document.h"

namespace zoo::ui {
namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

/// Below this a pose and the clip's value are the same (positions: relative to the scene; rotations: radians).
constexpr double kSamePosition = 1e-9, kSameAngle = 1e-7;

}  // namespace

/// Moving the playhead away from a pose that was not keyed: redo goes to the new frame (the clip poses the
/// tracked joints there), undo comes back to the old frame with the unkeyed pose as it was.
class LeaveUnkeyedPose final : public QUndoCommand {
 public:
  LeaveUnkeyedPose(Document* doc, int from, int to, bool exact)
      : QUndoCommand(QCoreApplication::translate("zoo::ui", "Leave unkeyed pose at frame %1").arg(from)),
        doc_(doc),
        from_(from),
        to_(to),
        exact_(exact),
        targets_(doc->handle_targets()),
        rotations_(doc->rotations()) {}
  void redo() override { doc_->apply_frame_pose(to_, targets_, rotations_, true, exact_); }
  void undo() override { doc_->apply_frame_pose(from_, targets_, rotations_, false, true); }

 private:
  Document* doc_;
  int from_, to_;
  bool exact_;
  HandleTargets targets_;
  RotationTargets rotations_;
};

QUndoCommand* make_leave_unkeyed_pose(Document* doc, int from, int to, bool exact) {
  return new LeaveUnkeyedPose(doc, from, to, exact);
}

// ---- rotations -------------------------------------------------------------------------------------------

bool Document::can_rotate(int joint, QString* why) const {
  QString reason;
  if (!skeleton_ || joint < 0 || joint >= joint_count())
    reason = tr("Select a joint first (click it), then rotate it (Shift+R).");
  else if (skeleton_->children(joint).empty())
    reason = tr("Joint '%1' has no bone below it to rotate: rotate its parent '%2' instead.")
                 .arg(qs(skeleton_->joint(joint).name), skeleton_->joint(joint).parent >= 0
                                                            ? qs(skeleton_->joint(skeleton_->joint(joint).parent).name)
                                                            : QString());
  if (why) *why = reason;
  return reason.isEmpty();
}

Eigen::Quaterniond Document::current_rotation(int joint) const {
  if (auto it = rotations_.find(joint); it != rotations_.end()) return it->second;
  if (const int t = track_of_joint(joint); t >= 0)
    if (auto q = clip_.tracks[static_cast<size_t>(t)].evaluate_rotation(frame_)) return *q;
  if (auto q = rig_->bone_rotation(joint)) return *q;
  return Eigen::Quaterniond::Identity();
}

void Document::change_rotations(RotationTargets rotations, const QString& text, int merge_key) {
  undo_->push(new ChangeRotations(this, text, std::move(rotations), merge_key));
}

void Document::change_pose(HandleTargets targets, RotationTargets rotations, const QString& text) {
  if (targets == targets_ && same_rotations(rotations, rotations_)) return;
  undo_->beginMacro(text);
  if (targets != targets_) change_handle_targets(std::move(targets), text);
  if (!same_rotations(rotations, rotations_)) change_rotations(std::move(rotations), text);
  undo_->endMacro();
}

bool Document::rotate_joint(int key, int joint, const Eigen::Quaterniond& rotation) {
  QString why;
  if (!can_rotate(joint, &why)) {
    Q_EMIT message(why);
    return false;
  }
  if (!rotation.coeffs().allFinite() || rotation.norm() < 1e-12) return false;
  RotationTargets r = rotations_;
  r[joint] = rotation.normalized();
  change_rotations(std::move(r), tr("Rotate '%1'").arg(qs(skeleton_->joint(joint).name)), key);
  return true;
}

void Document::apply_rotations(const RotationTargets& rotations) {
  bool keys_changed = rotations.size() != rotations_.size();
  for (auto a = rotations.cbegin(), b = rotations_.cbegin(); !keys_changed && a != rotations.cend(); ++a, ++b)
    keys_changed = a->first != b->first;
  const int joint = only_changed_joint(
      rotations_, rotations,
      [](const Eigen::Quaterniond& x, const Eigen::Quaterniond& y) { return x.coeffs() == y.coeffs(); });
  rotations_.clear();
  for (const auto& [j, q] : rotations)
    if (j >= 0 && j < joint_count() && q.coeffs().allFinite()) rotations_.emplace(j, q.normalized());
  ++pose_data_generation_;
  solve_pose();
  Q_EMIT changed(
      {DocumentChange::Pose | (keys_changed ? DocumentChange::Handles : 0u), last_stats_.surface_changed, joint});
}

// ---- gestures --------------------------------------------------------------------------------------------

int Document::begin_pose_gesture(int joint, const QString& text) {
  if (gesture_open_) end_pose_gesture(true);
  const int key = begin_drag();
  undo_->beginMacro(text);
  gesture_open_ = true;
  gesture_joint_ = joint;
  gesture_text_ = text;
  if (joint >= 0 && joint < joint_count() && !is_handle(joint)) {
    // The joint becomes a control point where it is now (a rotation's pivot; what a point drag moves).
    HandleTargets t = targets_;
    t[joint] = posed_joints_.row(joint).transpose();
    change_handle_targets(std::move(t), tr("Add control point '%1'").arg(qs(skeleton_->joint(joint).name)), key);
  }
  return key;
}

void Document::end_pose_gesture(bool keep) {
  if (!gesture_open_) return;
  if (keep && auto_key_ && gesture_joint_ >= 0) auto_key_joint(gesture_joint_);
  undo_->endMacro();
  gesture_open_ = false;
  const int joint = gesture_joint_;
  gesture_joint_ = -1;
  end_drag();
  const int top = undo_->index() - 1;
  const QUndoCommand* macro = top >= 0 ? undo_->command(top) : nullptr;
  const bool empty = macro && macro->text() == gesture_text_ && macro->childCount() == 0;
  if (!keep || empty) {
    if (macro && macro->text() == gesture_text_) {
      undo_->undo();
      drop_undone_step(undo_);
    }
    return;
  }
  // The first drag with a single control point moves the whole animal: say how to pin (once for that
  // point; again only after the pose had other control points).
  if (targets_.size() != 1 || !rotations_.empty()) {
    single_point_hinted_ = -1;
  } else if (joint >= 0 && targets_.begin()->first != single_point_hinted_) {
    single_point_hinted_ = targets_.begin()->first;
    Q_EMIT message(
        tr("With one control point the whole animal follows it: make the feet control points (select, "
           "C) to pin them where they stand."));
  }
}

// ---- auto-key and unkeyed changes ------------------------------------------------------------------------

void Document::set_auto_key(bool on) {
  if (on == auto_key_) return;
  auto_key_ = on;
  Q_EMIT autoKeyChanged(on);
}

int Document::key_joint(AnimationClip& c, int joint) const {
  const std::string& name = skeleton_->joint(joint).name;
  AnimationTrack* t = c.find_joint(name);
  if (!t) {
    c.tracks.push_back(AnimationTrack{name, -1, {}});
    t = &c.tracks.back();
  }
  if (auto it = targets_.find(joint); it != targets_.end()) {
    AnimationKey k;
    k.frame = frame_;
    k.position = it->second;
    for (const AnimationKey& old : t->keys)
      if (old.frame == k.frame) {  // re-keying keeps the interpolation and the handles
        k.interpolation = old.interpolation;
        k.handles = old.handles;
      }
    t->set_key(k);
  }
  if (auto it = rotations_.find(joint); it != rotations_.end()) {
    RotationKey k;
    k.frame = frame_;
    k.rotation = it->second;
    for (const RotationKey& old : t->rotation_keys)
      if (old.frame == k.frame) k.interpolation = old.interpolation;
    t->set_rotation_key(k);
  }
  return static_cast<int>(t - c.tracks.data());
}

void Document::auto_key_joint(int joint) {
  if (!skeleton_ || joint < 0 || joint >= joint_count()) return;
  AnimationClip c = clip_;
  key_joint(c, joint);
  if (c == clip_) return;
  change_clip(std::move(c), tr("Auto-key '%1' at frame %2").arg(qs(skeleton_->joint(joint).name)).arg(frame_));
}

std::set<int> Document::unkeyed_tracks() const {
  std::set<int> out;
  const double scale = std::max(1e-12, bounding_box_diagonal(mesh_.V));  // (0 for no mesh yet)
  for (size_t k = 0; k < clip_.tracks.size(); ++k) {
    const int j = joint_of_track(static_cast<int>(k));
    if (j < 0) continue;
    const AnimationTrack& t = clip_.tracks[k];
    if (auto it = targets_.find(j); it != targets_.end() && !t.keys.empty())
      if (auto v = t.evaluate(frame_); v && (*v - it->second).norm() > kSamePosition * scale) out.insert(int(k));
    if (auto it = rotations_.find(j); it != rotations_.end() && !t.rotation_keys.empty())
      if (auto q = t.evaluate_rotation(frame_); q && q->angularDistance(it->second) > kSameAngle) out.insert(int(k));
  }
  return out;
}

void Document::apply_frame_pose(int frame, const HandleTargets& targets, const RotationTargets& rotations,
                                bool follow_clip, bool exact) {
  frame = std::clamp(frame, clip_.first_frame, clip_.last_frame);
  const bool moved = frame != frame_;
  frame_ = frame;
  targets_ = targets;
  rotations_ = rotations;
  ++pose_data_generation_;
  if (moved) Q_EMIT currentFrameChanged(frame_);
  if (follow_clip) {
    pose_frame(exact);
  } else {
    solve_pose();  // the pose as it was made (not the clip's)
    Q_EMIT changed({DocumentChange::Pose, last_stats_.surface_changed, -1});
  }
}

// ---- onion skin ------------------------------------------------------------------------------------------

std::uint64_t Document::onion_key() const {
  std::uint64_t k = pose_data_generation_;
  for (const std::uint64_t v :
       {rig_generation(), static_cast<std::uint64_t>(frame_ + (1 << 20)),
        static_cast<std::uint64_t>(display_.onion_before), static_cast<std::uint64_t>(display_.onion_after),
        static_cast<std::uint64_t>(display_.onion_step)})
    k = k * 1000003ull + v;
  return k;
}

std::vector<Document::Ghost> Document::onion_ghosts() const {
  std::vector<Ghost> out;
  if (!display_.onion_skin || !skeleton_) return out;
  // Bake once per change (handles held as the project's; not during a drag: its ghosts stay).
  if ((onion_baked_for_ != pose_data_generation_ || onion_baked_rig_ != rig_generation()) && current_drag_ == 0) {
    HandleTargets held = targets_;
    onion_frames_ = rig_->bake_joint_positions(clip_, held);
    onion_baked_for_ = pose_data_generation_;
    onion_baked_rig_ = rig_generation();
  }
  if (onion_frames_.size() != static_cast<size_t>(clip_.last_frame - clip_.first_frame + 1)) return out;
  const int step = std::max(1, display_.onion_step);
  auto add = [&](int offset) {
    const int f = frame_ + offset;
    if (f < clip_.first_frame || f > clip_.last_frame) return;
    const Points& J = onion_frames_[static_cast<size_t>(f - clip_.first_frame)];
    if (J.rows() == joint_count()) out.push_back({offset, &J});
  };
  for (int k = std::max(0, display_.onion_before); k >= 1; --k) add(-k * step);
  for (int k = 1; k <= std::max(0, display_.onion_after); ++k) add(k * step);
  return out;
}

// ---- pose tools --------------------------------------------------------------------------------------------

int Document::copy_pose(bool selected_only) {
  pose_clipboard_.clear();
  if (!skeleton_) return 0;
  std::set<int> joints;
  if (selected_only) {
    if (selected_ >= 0 && selected_ < joint_count()) joints.insert(selected_);
  } else {
    for (const auto& kv : targets_) joints.insert(kv.first);
    for (const auto& kv : rotations_) joints.insert(kv.first);
  }
  for (int j : joints) {
    CopiedPose c;
    c.joint = skeleton_->joint(j).name;
    c.position = is_handle(j) ? targets_.at(j) : Vec3(posed_joints_.row(j).transpose());
    if (has_rotation(j)) c.rotation = rotations_.at(j);
    pose_clipboard_.push_back(std::move(c));
  }
  Q_EMIT message(pose_clipboard_.empty()
                     ? tr("Nothing to copy: select a joint (or make control points) first.")
                     : tr("Copied the pose of %n joint(s).", nullptr, static_cast<int>(pose_clipboard_.size())));
  return static_cast<int>(pose_clipboard_.size());
}

bool Document::paste_pose(bool mirrored) {
  if (!skeleton_ || pose_clipboard_.empty()) {
    Q_EMIT message(tr("Nothing to paste: copy a pose first (Ctrl+Shift+C)."));
    return false;
  }
  const SymmetryPlane* plane = mirrored ? symmetry_plane() : nullptr;
  if (mirrored && !plane) {
    Q_EMIT message(tr("Paste mirrored needs the mesh's symmetry plane, and none was found for this mesh."));
    return false;
  }
  HandleTargets targets = targets_;
  RotationTargets rotations = rotations_;
  int pasted = 0;
  for (const CopiedPose& c : pose_clipboard_) {
    int j = skeleton_->find(c.joint);
    if (j < 0) continue;
    if (mirrored) j = mirror_twin(j);
    if (j < 0) continue;
    if (c.position) targets[j] = plane ? plane->reflect(*c.position) : *c.position;
    if (c.rotation && !skeleton_->children(j).empty()) {
      Eigen::Quaterniond q = *c.rotation;
      if (plane) {  // reflection R' = M R M (M the plane's reflection): a proper rotation again
        const Eigen::Matrix3d M = Eigen::Matrix3d::Identity() - 2.0 * plane->normal * plane->normal.transpose();
        q = Eigen::Quaterniond(Eigen::Matrix3d(M * q.toRotationMatrix() * M)).normalized();
      }
      rotations[j] = q;
    }
    ++pasted;
  }
  if (pasted == 0) {
    Q_EMIT message(tr("None of the copied joints is in this skeleton."));
    return false;
  }
  change_pose(std::move(targets), std::move(rotations), mirrored ? tr("Paste pose mirrored") : tr("Paste pose"));
  return true;
}

bool Document::reset_pose_of(bool selected_only) {
  if (!skeleton_) return false;
  HandleTargets targets = targets_;
  RotationTargets rotations = rotations_;
  if (selected_only) {
    if (selected_ < 0 || selected_ >= joint_count()) {
      Q_EMIT message(tr("Select a joint first, then reset it to rest (Alt+R)."));
      return false;
    }
    if (targets.count(selected_)) targets[selected_] = skeleton_->joint(selected_).position;
    rotations.erase(selected_);
  } else {
    for (auto& [j, p] : targets) p = skeleton_->joint(j).position;
    rotations.clear();
  }
  if (targets == targets_ && same_rotations(rotations, rotations_)) {
    Q_EMIT message(tr("Already at rest."));
    return false;
  }
  change_pose(
      std::move(targets), std::move(rotations),
      selected_only ? tr("Reset '%1' to rest").arg(qs(skeleton_->joint(selected_).name)) : tr("Reset pose to rest"));
  return true;
}

bool Document::select_mirror() {
  const int t = mirror_twin(selected_);
  if (selected_ < 0 || t < 0 || t == selected_) {
    Q_EMIT message(selected_ < 0 ? tr("Select a joint first.")
                                 : tr("Joint '%1' has no mirror twin (it lies on the symmetry plane or has no "
                                      "other side).")
                                       .arg(qs(skeleton_->joint(selected_).name)));
    return false;
  }
  set_selected_joint(t);
  return true;
}

}  // namespace zoo::ui
