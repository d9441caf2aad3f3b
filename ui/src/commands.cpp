#include "zoo/ui/commands.h"

#include "zoo/project.h"

#include <QCoreApplication>

#include "zoo/ui/document.h"

namespace zoo::ui {

void drop_undone_step(QUndoStack* stack) {
  struct Drop final : QUndoCommand {
    void redo() override { setObsolete(true); }
  };
  stack->push(new Drop);
}

HandleTargets ChangeHandleTargets::get_value() const { return doc_->handle_targets(); }
void ChangeHandleTargets::set_value(const HandleTargets& value) { doc_->apply_handle_targets(value); }

RotationTargets ChangeRotations::get_value() const { return doc_->rotations(); }
void ChangeRotations::set_value(const RotationTargets& value) { doc_->apply_rotations(value); }

AnimationClip ChangeClip::get_value() const { return doc_->clip(); }
void ChangeClip::set_value(const AnimationClip& value) { doc_->apply_clip(value); }

ChangeUpAxis::ChangeUpAxis(Document* doc, UpAxis up)
    : ChangeValue(
          doc, kChangeUpAxisId,
          QCoreApplication::translate("zoo::ui", "Set up axis to %1").arg(QString::fromLatin1(up_axis_name(up))), up) {}
UpAxis ChangeUpAxis::get_value() const { return doc_->up_axis(); }
void ChangeUpAxis::set_value(const UpAxis& value) { doc_->apply_up_axis(value); }

ChangeRefineSurface::ChangeRefineSurface(Document* doc, bool on)
    : ChangeValue(doc, kChangeRefineSurfaceId,
                  on ? QCoreApplication::translate("zoo::ui", "Turn surface refinement on")
                     : QCoreApplication::translate("zoo::ui", "Turn surface refinement off"),
                  on) {}
bool ChangeRefineSurface::get_value() const { return doc_->refine_surface(); }
void ChangeRefineSurface::set_value(const bool& value) { doc_->apply_refine_surface(value); }

SetSkeleton::SetSkeleton(Document* doc, std::optional<Skeleton> skeleton, const QString& source_path, int merge_key)
    : QUndoCommand(skeleton ? QCoreApplication::translate("zoo::ui", "Import skeleton")
                            : QCoreApplication::translate("zoo::ui", "Remove skeleton")),
      doc_(doc),
      new_(std::move(skeleton)),
      new_path_(source_path),
      merge_key_(merge_key) {}

namespace {

// The pseudo edits that go with skeleton `to` when the skeleton changes from `from` (see SetSkeleton).
PseudoEdits pseudo_edits_for(const PseudoEdits& old, const std::optional<Skeleton>& from,
                             const std::optional<Skeleton>& to) {
  PseudoEdits e;
  e.delta = old.delta;
  if (!to) return e;
  bool same_layout = from && from->joint_count() == to->joint_count();
  for (int j = 0; same_layout && j < to->joint_count(); ++j) same_layout = from->joint(j).parent == to->joint(j).parent;
  for (const auto& [name, d] : old.bone_delta) {
    // Same layout: follow the joint by index (a rename keeps its δ); otherwise by name.
    const int j = same_layout ? from->find(name) : to->find(name);
    if (j >= 0 && to->bone_of_joint(j) >= 0) e.bone_delta[to->joint(j).name] = d;
  }
  if (same_layout) e.offsets = old.offsets;
  return e;
}

}  // namespace

void SetSkeleton::redo() {
  if (!captured_) {
    old_ = doc_->skeleton_opt();
    old_path_ = doc_->skeleton_path();
    old_targets_ = doc_->handle_targets();
    old_rotations_ = doc_->rotations();
    old_pseudo_ = doc_->pseudo_edits();
    captured_ = true;
  }
  doc_->apply_pseudo_edits(pseudo_edits_for(old_pseudo_, old_, new_), false);
  doc_->apply_skeleton(new_, new_path_, {}, {});
}

void SetSkeleton::undo() {
  doc_->apply_pseudo_edits(old_pseudo_, false);
  doc_->apply_skeleton(old_, old_path_, old_targets_, old_rotations_);
}

bool SetSkeleton::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const SetSkeleton*>(other);
  if (!o || merge_key_ == 0 || o->merge_key_ != merge_key_) return false;
  new_ = o->new_;
  new_path_ = o->new_path_;
  setText(o->text());
  // A drag that ends where it started (Esc) leaves no step behind.
  bool same = old_.has_value() == new_.has_value() && new_path_ == old_path_;
  if (same && old_) {
    same = old_->joint_count() == new_->joint_count();
    for (int j = 0; same && j < old_->joint_count(); ++j)
      same = old_->joint(j).name == new_->joint(j).name && old_->joint(j).parent == new_->joint(j).parent &&
             old_->joint(j).position == new_->joint(j).position;
  }
  if (same && old_targets_.empty() && old_rotations_.empty()) setObsolete(true);
  return true;
}

PseudoEdits ChangePseudoEdits::get_value() const { return doc_->pseudo_edits(); }
void ChangePseudoEdits::set_value(const PseudoEdits& value) { doc_->apply_pseudo_edits(value); }

}  // namespace zoo::ui
