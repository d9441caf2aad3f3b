// Document: the skeleton and its edits by hand (import, extrude, delete, rename, reparent, move, and the
// authoring operations of zoo/skeleton_edit.h with X-mirror), and the skeleton-against-mesh check.
#include <QFileInfo>
#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "zoo/error.h"
#include "zoo/mesh_raycast.h"
#include "zoo/skeleton_io.h"
#include "zoo/ui/commands.h"
#include "zoo/ui/document.h"

namespace zoo::ui {

// ---- import and plain edits --------------------------------------------------------------------------------

void Document::set_skeleton(std::optional<Skeleton> skeleton, const QString& source_path) {
  if (skeleton && has_mesh()) {
    // A skeleton made for another mesh or in other units lands far away; say so instead of showing nonsense.
    double outside = 0, diag = 0;
    if (const int j = joint_far_outside(*skeleton, mesh_.V, &outside, &diag); j >= 0)
      throw InvalidInput("skeleton" + (source_path.isEmpty() ? std::string() : " " + source_path.toStdString()) +
                         ": joint '" + skeleton->joint(j).name + "' lies " + std::to_string(outside) +
                         " units outside the mesh's bounding box (diagonal " + std::to_string(diag) +
                         "): is it the skeleton of another mesh or in other units?");
  }
  undo_->push(new SetSkeleton(this, std::move(skeleton), source_path));
}

void Document::import_skeleton_file(const QString& path) {
  Skeleton s = read_skeleton(path.toStdString());  // throws zoo::Error naming file and line
  set_skeleton(std::move(s), QFileInfo(path).absoluteFilePath());
}

void Document::push_skeleton_edit(Skeleton skeleton, const QString& text, int select,
                                  std::optional<AnimationClip> clip) {
  // With a clip (tracks renamed or dropped with their joint): skeleton and clip change in one undo step.
  if (clip) undo_->beginMacro(text);
  auto* cmd = new SetSkeleton(this, std::move(skeleton), skeleton_path_);
  cmd->setText(text);
  undo_->push(cmd);
  if (clip) {
    undo_->push(new ChangeClip(this, text, std::move(*clip)));
    undo_->endMacro();
  }
  set_selected_joint(select);
}

int Document::extrude_joint(int joint) {
  if (!skeleton_ || joint < 0 || joint >= joint_count()) {
    Q_EMIT message(tr("Select a joint first, then press E to add a child joint to it."));
    return -1;
  }
  std::vector<Joint> joints = skeleton_->joints();
  const Joint& from = joints[static_cast<size_t>(joint)];
  Vec3 dir;
  if (from.parent >= 0) {
    dir = 0.5 * (from.position - joints[static_cast<size_t>(from.parent)].position);
  } else {
    const double size = has_mesh() ? bounding_box_diagonal(mesh_.V) : 1.0;
    dir = 0.1 * size * up_direction();
  }
  if (!dir.allFinite() || dir.norm() == 0) dir = Vec3(0, 0.1, 0);
  std::string name = from.name + ".child";
  for (int k = 2; skeleton_->find(name) >= 0; ++k) name = from.name + ".child" + std::to_string(k);
  joints.push_back(Joint{name, from.position + dir, joint});
  const int added = static_cast<int>(joints.size()) - 1;
  push_skeleton_edit(Skeleton(std::move(joints)), tr("Add joint '%1'").arg(QString::fromStdString(name)), added);
  return added;
}

bool Document::delete_joint(int joint) {
  if (!skeleton_ || joint < 0 || joint >= joint_count()) {
    Q_EMIT message(tr("Select a joint first, then press Delete to remove it."));
    return false;
  }
  const std::vector<Joint>& old = skeleton_->joints();
  const int parent = old[static_cast<size_t>(joint)].parent;
  if (parent < 0 && skeleton_->children(joint).size() > 1) {
    Q_EMIT message(tr("The root '%1' has several children: delete or reparent them first.")
                       .arg(QString::fromStdString(old[static_cast<size_t>(joint)].name)));
    return false;
  }
  if (old.size() <= 2) {
    Q_EMIT message(tr("A skeleton needs at least one bone (two joints)."));
    return false;
  }
  std::optional<Skeleton> next = edit_with_twin(joint, [](const Skeleton& k, int j) { return dissolve_joint(k, j); });
  if (!next) return false;
  const QString name = QString::fromStdString(old[static_cast<size_t>(joint)].name);
  // The joint's animation track goes with it (undo brings both back).
  std::optional<AnimationClip> clip = clip_without_lost_joints(*next);
  const int select = parent >= 0 ? next->find(old[static_cast<size_t>(parent)].name) : -1;
  push_skeleton_edit(std::move(*next), tr("Delete joint '%1'").arg(name), select, std::move(clip));
  return true;
}

bool Document::rename_joint(int joint, const QString& name) {
  if (!skeleton_ || joint < 0 || joint >= joint_count()) return false;
  const std::string n = name.trimmed().toStdString();
  if (n.empty() || n.find_first_of(" \t\r\n") != std::string::npos) {
    Q_EMIT message(tr("A joint name must be non-empty and without spaces."));
    return false;
  }
  const int other = skeleton_->find(n);
  if (other == joint) return false;
  if (other >= 0) {
    Q_EMIT message(tr("There is already a joint named '%1'.").arg(QString::fromStdString(n)));
    return false;
  }
  std::vector<Joint> joints = skeleton_->joints();
  const QString old_name = QString::fromStdString(joints[static_cast<size_t>(joint)].name);
  joints[static_cast<size_t>(joint)].name = n;
  // Tracks name their joint: the track follows the rename.
  std::optional<AnimationClip> clip;
  if (clip_.find_joint(old_name.toStdString())) {
    clip = clip_;
    clip->find_joint(old_name.toStdString())->joint = n;
  }
  push_skeleton_edit(Skeleton(std::move(joints)),
                     tr("Rename joint '%1' to '%2'").arg(old_name, QString::fromStdString(n)), joint, std::move(clip));
  return true;
}

bool Document::move_joint(int drag_key, int joint, const Vec3& position) {
  if (!skeleton_ || joint < 0 || joint >= joint_count() || !position.allFinite()) return false;
  std::vector<Joint> joints = skeleton_->joints();
  if (joints[static_cast<size_t>(joint)].position == position) return true;
  joints[static_cast<size_t>(joint)].position = position;
  // X-mirror: the twin follows as the mirror image (a centre joint is its own twin and moves alone).
  if (x_mirror_)
    if (const int t = mirror_twin(joint); t >= 0 && t != joint)
      if (const SymmetryPlane* plane = symmetry_plane())
        joints[static_cast<size_t>(t)].position = plane->reflect(position);
  // Set before the push: the Skeleton change's handlers see that a drag is running and wait for its end.
  if (drag_key != 0 && drag_key == current_drag_) skeleton_drag_moved_ = true;
  auto* cmd = new SetSkeleton(this, Skeleton(std::move(joints)), skeleton_path_, drag_key);
  cmd->setText(tr("Move joint '%1'").arg(QString::fromStdString(skeleton_->joint(joint).name)));
  undo_->push(cmd);
  set_selected_joint(joint);
  return true;
}

bool Document::set_joint_parent(int joint, int parent) {
  if (!skeleton_ || joint < 0 || joint >= joint_count()) {
    Q_EMIT message(tr("Select a joint first, then choose its new parent."));
    return false;
  }
  const QString name = QString::fromStdString(skeleton_->joint(joint).name);
  if (parent < 0 || parent >= joint_count()) {
    Q_EMIT message(tr("Joint '%1' cannot become a second root: a skeleton has exactly one root.").arg(name));
    return false;
  }
  const QString pname = QString::fromStdString(skeleton_->joint(parent).name);
  if (skeleton_->joint(joint).parent < 0) {
    Q_EMIT message(tr("'%1' is the root: it has no parent to change (reparent its children instead).").arg(name));
    return false;
  }
  if (skeleton_->joint(joint).parent == parent) return false;
  for (int a = parent; a >= 0; a = skeleton_->joint(a).parent)
    if (a == joint) {
      Q_EMIT message(
          parent == joint
              ? tr("Joint '%1' cannot be its own parent.").arg(name)
              : tr("'%1' is below '%2' in the tree: making it the parent would be a cycle.").arg(pname, name));
      return false;
    }
  std::vector<Joint> joints = skeleton_->joints();
  joints[static_cast<size_t>(joint)].parent = parent;
  push_skeleton_edit(Skeleton(std::move(joints)), tr("Set parent of '%1' to '%2'").arg(name, pname), joint);
  return true;
}

void Document::export_skeleton_file(const QString& path) const {
  if (!skeleton_) throw InvalidInput("export skeleton: the document has no skeleton");
  write_skeleton(path.toStdString(), *skeleton_);  // atomic: temporary file + rename
}

// ---- authoring -----------------------------------------------------------------------------------------------

namespace {
QString qs(const std::string& s) { return QString::fromStdString(s); }
const Vec3 kAxes[6] = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
}  // namespace

const MeshRayCaster* Document::rest_caster() const {
  if (!has_mesh()) return nullptr;
  if (caster_mesh_ != mesh_generation_) {
    caster_mesh_ = mesh_generation_;
    caster_.reset();
    try {
      caster_ = std::make_shared<const MeshRayCaster>(mesh_);
    } catch (const Error&) {
      // A surface Embree cannot take: no snap, no inside test (the callers say so).
    }
  }
  return caster_.get();
}

const SymmetryPlane* Document::symmetry_plane() const {
  if (!has_mesh()) return nullptr;
  if (symmetry_mesh_ != mesh_generation_) {
    symmetry_mesh_ = mesh_generation_;
    symmetry_.reset();
    try {
      SymmetryOptions o;
      o.up = up_direction();
      symmetry_ = find_symmetry_plane(mesh_, o);
    } catch (const InvalidInput&) {}
  }
  return symmetry_ ? &*symmetry_ : nullptr;
}

int Document::mirror_twin(int joint) const {
  if (!skeleton_ || joint < 0 || joint >= joint_count()) return -1;
  const SymmetryPlane* plane = symmetry_plane();
  if (!plane) {
    const int k = skeleton_->find(mirror_name(skeleton_->joint(joint).name));
    return has_side_suffix(skeleton_->joint(joint).name) ? k : joint;
  }
  return mirror_joint_map(*skeleton_, *plane)[static_cast<size_t>(joint)];
}

int Document::forward_axis() const {
  if (forward_axis_ >= 0) return forward_axis_;
  // The horizontal axis along which the mesh is longest (animals are longer than wide), positive.
  if (!has_mesh()) return 0;
  const Vec3 ext = (mesh_.V.colwise().maxCoeff() - mesh_.V.colwise().minCoeff()).transpose();
  int up = 0;
  up_direction().cwiseAbs().maxCoeff(&up);
  const int a = up == 0 ? 1 : 0, b = up == 2 ? 1 : 2;  // the horizontal axes
  return ext(a) >= ext(b) ? 2 * a : 2 * b;
}

void Document::set_forward_axis(int signed_axis) {
  if (signed_axis < 0 || signed_axis > 5) return;
  forward_axis_ = signed_axis;
  Q_EMIT displayChanged();
  Q_EMIT message(
      tr("Forward (where the head is): %1").arg(QStringLiteral("+X -X +Y -Y +Z -Z").split(' ')[signed_axis]));
}

Vec3 Document::forward_direction() const { return kAxes[forward_axis()]; }

void Document::set_x_mirror(bool on) {
  if (on == x_mirror_) return;
  x_mirror_ = on;
  if (on && has_mesh() && !symmetry_plane())
    Q_EMIT message(tr("X-mirror: no symmetry plane was found for this mesh; twins are matched by name only"));
  Q_EMIT displayChanged();
}

std::optional<AnimationClip> Document::clip_without_lost_joints(const Skeleton& next) const {
  std::optional<AnimationClip> clip;
  for (const AnimationTrack& t : clip_.tracks)
    if (!t.joint.empty() && next.find(t.joint) < 0) {
      if (!clip) clip = clip_;
      std::erase_if(clip->tracks, [&](const AnimationTrack& x) { return x.joint == t.joint; });
    }
  return clip;
}

template <class Edit>
std::optional<Skeleton> Document::edit_with_twin(int joint, Edit edit) {
  const std::string name = skeleton_->joint(joint).name;
  const int twin = x_mirror_ ? mirror_twin(joint) : -1;
  const std::string twin_name = twin >= 0 && twin != joint ? skeleton_->joint(twin).name : std::string();
  try {
    Skeleton s = edit(*skeleton_, joint);
    if (!twin_name.empty())
      if (const int t = s.find(twin_name); t >= 0) s = edit(s, t);
    return s;
  } catch (const InvalidInput& e) {
    Q_EMIT message(qs(e.what()));
    return std::nullopt;
  }
}

int Document::add_joint_at(const Vec3& position) {
  if (!has_mesh() || !position.allFinite()) return -1;
  if (!skeleton_ || skeleton_->empty()) {
    push_skeleton_edit(skeleton_with_root(position), tr("Place root joint"), 0);
    Q_EMIT message(tr("Root joint placed. Ctrl+click on the mesh adds a child of the selected joint there."));
    return 0;
  }
  const int parent = selected_;
  if (parent < 0 || parent >= joint_count()) {
    Q_EMIT message(tr("Select the joint to add to (click it), then Ctrl+click on the mesh to add a child there."));
    return -1;
  }
  const Skeleton& k = *skeleton_;
  const std::string pname = k.joint(parent).name;
  const SymmetryPlane* plane = x_mirror_ ? symmetry_plane() : nullptr;
  // The side of the new joint: its parent's, or (mirrored, a centre parent) the side of the plane it is on.
  std::string side = has_side_suffix(pname) ? pname.substr(pname.size() - 2) : std::string();
  int twin_parent = -1;
  if (plane) {
    const int pt = mirror_twin(parent);
    if (!side.empty()) {
      twin_parent = pt != parent ? pt : -1;
    } else {
      const Vec3 left = left_from_labels(k, *plane).value_or(up_direction().cross(forward_direction()));
      side = side_suffix_at(*plane, left, position, 0.02 * bounding_box_diagonal(mesh_.V));
      if (!side.empty()) twin_parent = parent;
    }
  }
  // A name free on both sides: "joint.L" / "joint.R", "joint.2.L" / "joint.2.R", ...
  std::string name;
  for (int n = 1;; ++n) {
    name = "joint" + (n > 1 ? "." + std::to_string(n) : std::string()) + side;
    if (k.find(name) < 0 && (twin_parent < 0 || k.find(mirror_name(name)) < 0)) break;
  }
  Skeleton s = add_child_joint(k, parent, position, name);
  const int added = s.joint_count() - 1;
  if (twin_parent >= 0) s = add_child_joint(s, twin_parent, plane->reflect(position), mirror_name(name));
  push_skeleton_edit(
      std::move(s),
      twin_parent >= 0 ? tr("Add joints '%1' and its mirror").arg(qs(name)) : tr("Add joint '%1'").arg(qs(name)),
      added);
  return added;
}

int Document::subdivide_bone(int joint) {
  if (!skeleton_ || joint < 0 || joint >= joint_count()) {
    Q_EMIT message(tr("Select the joint at the end of the bone to subdivide."));
    return -1;
  }
  const int before = joint_count();
  std::optional<Skeleton> s = edit_with_twin(joint, [](const Skeleton& k, int j) { return zoo::subdivide_bone(k, j); });
  if (!s) return -1;
  const QString name = qs(skeleton_->joint(joint).name);
  push_skeleton_edit(std::move(*s), tr("Subdivide bone '%1'").arg(name), before);
  return before;
}

bool Document::delete_subtree(int joint) {
  if (!skeleton_ || joint < 0 || joint >= joint_count()) {
    Q_EMIT message(tr("Select a joint first, then Shift+Delete removes it and everything below it."));
    return false;
  }
  const QString name = qs(skeleton_->joint(joint).name);
  if (skeleton_->joint(joint).parent >= 0 &&
      skeleton_->joint_count() - static_cast<int>(subtree_of(*skeleton_, joint).size()) < 2) {
    Q_EMIT message(tr("A skeleton needs at least one bone (two joints)."));
    return false;
  }
  std::optional<Skeleton> s = edit_with_twin(joint, [](const Skeleton& k, int j) { return zoo::delete_subtree(k, j); });
  if (!s) return false;
  const int parent = s->find(skeleton_->joint(skeleton_->joint(joint).parent).name);
  std::optional<AnimationClip> clip = clip_without_lost_joints(*s);
  push_skeleton_edit(std::move(*s), tr("Delete '%1' and its children").arg(name), parent, std::move(clip));
  return true;
}

bool Document::symmetrize(MirrorSource source) {
  if (!skeleton_) {
    Q_EMIT message(tr("Symmetrize: there is no skeleton yet."));
    return false;
  }
  const SymmetryPlane* plane = symmetry_plane();
  if (!plane) {
    Q_EMIT message(tr("Symmetrize: no symmetry plane was found for this mesh."));
    return false;
  }
  try {
    SymmetrizeReport rep;
    Skeleton s = zoo::symmetrize(*skeleton_, *plane, source, false, &rep);
    if (s == *skeleton_) {
      Q_EMIT message(tr("Symmetrize: the skeleton already is symmetric."));
      return false;
    }
    push_skeleton_edit(std::move(s), tr("Symmetrize skeleton"), selected_);
    Q_EMIT message(qs(rep.message));
    return true;
  } catch (const InvalidInput& e) {
    Q_EMIT message(qs(e.what()));
    return false;
  }
}

void Document::replace_skeleton(Skeleton skeleton, const QString& text) {
  std::optional<AnimationClip> clip = clip_without_lost_joints(skeleton);
  auto* cmd = new SetSkeleton(this, std::move(skeleton), QString());
  cmd->setText(text);
  if (clip) undo_->beginMacro(text);
  undo_->push(cmd);
  if (clip) {
    undo_->push(new ChangeClip(this, text, std::move(*clip)));
    undo_->endMacro();
  }
}

bool Document::new_from_template(SkeletonTemplate t) {
  if (!has_mesh()) return false;
  TemplateFitOptions o;
  o.up = up_direction();
  o.forward = forward_direction();
  if (std::abs(o.forward.dot(o.up)) > 0.9) {
    Q_EMIT message(tr("New from template: the forward axis is the up axis; choose another (Skeleton ▸ Forward)."));
    return false;
  }
  try {
    Skeleton s = fit_skeleton_template(mesh_, t, o, rest_caster());
    replace_skeleton(std::move(s),
                     tr("New %1 skeleton from template").arg(QString::fromLatin1(skeleton_template_name(t))));
    return true;
  } catch (const InvalidInput& e) {
    Q_EMIT message(tr("New from template: %1").arg(qs(e.what())));
    return false;
  }
}

const SkeletonFit& Document::skeleton_fit() const {
  if (fit_skeleton_ != skeleton_generation_ + (mesh_generation_ << 32)) {
    fit_skeleton_ = skeleton_generation_ + (mesh_generation_ << 32);
    fit_ = {};
    if (const MeshRayCaster* c = rest_caster(); c && skeleton_) fit_ = check_skeleton_fit(*c, *skeleton_);
  }
  return fit_;
}

}  // namespace zoo::ui
