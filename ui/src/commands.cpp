#include "zoo/ui/commands.h"

#include <QCoreApplication>

#include "zoo/ui/document.h"

namespace zoo::ui {

HandleTargets ChangeHandleTargets::get_value() const { return doc_->handle_targets(); }
void ChangeHandleTargets::set_value(const HandleTargets& value) { doc_->apply_handle_targets(value); }

AnimationClip ChangeClip::get_value() const { return doc_->clip(); }
void ChangeClip::set_value(const AnimationClip& value) { doc_->apply_clip(value); }

ChangeUpAxis::ChangeUpAxis(Document* doc, UpAxis up)
    : ChangeValue(doc, kChangeUpAxisId,
                  QCoreApplication::translate("zoo::ui", "Set up axis to %1").arg(up == UpAxis::Y ? "Y" : "Z"), up) {}
UpAxis ChangeUpAxis::get_value() const { return doc_->up_axis(); }
void ChangeUpAxis::set_value(const UpAxis& value) { doc_->apply_up_axis(value); }

SetSkeleton::SetSkeleton(Document* doc, std::optional<Skeleton> skeleton, const QString& source_path)
    : QUndoCommand(skeleton ? QCoreApplication::translate("zoo::ui", "Import skeleton")
                            : QCoreApplication::translate("zoo::ui", "Remove skeleton")),
      doc_(doc), new_(std::move(skeleton)), new_path_(source_path) {}

void SetSkeleton::redo() {
  if (!captured_) {
    old_ = doc_->skeleton_opt();
    old_path_ = doc_->skeleton_path();
    old_targets_ = doc_->handle_targets();
    captured_ = true;
  }
  doc_->apply_skeleton(new_, new_path_, {});
}

void SetSkeleton::undo() { doc_->apply_skeleton(old_, old_path_, old_targets_); }

}  // namespace zoo::ui
