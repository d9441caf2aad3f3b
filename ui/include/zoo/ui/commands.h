#pragma once
// Undo commands: the only writers of the document's data (Tiled's changevalue.h pattern).
//
// ChangeValue<T> is the one generic value-change command: it remembers the value before its first redo()
// and the new value; commands with the same id() and the same non-zero merge key merge, so the hundreds of
// mouse moves of one drag become ONE undo step (Document::begin_drag hands out the key). A merge that lands
// back on the old value makes the command obsolete and QUndoStack drops it.
#include <QUndoCommand>
#include <QUndoStack>
#include <optional>

#include "zoo/animation.h"
#include "zoo/skeleton.h"
#include "zoo/ui/document.h"
#include "zoo/ui/pose_targets.h"

namespace zoo::ui {

class Document;

/// QUndoCommand::id() of each command kind (commands merge only with their own kind).
enum CommandId : int {
  kChangeHandleTargetsId = 1001,
  kChangeUpAxisId = 1002,
  kChangeClipId = 1003,
  kChangeRotationsId = 1004,
  kChangeRefineSurfaceId = 1005,
  // skeleton edit mode / pseudo-mesh editing
  kSetSkeletonId = 1101,
  kChangePseudoEditsId = 1102,
};

/// Value equality for ChangeValue (quaternions have no operator==).
template <typename T>
bool same_value(const T& a, const T& b) {
  return a == b;
}
inline bool same_value(const RotationTargets& a, const RotationTargets& b) { return same_rotations(a, b); }

template <typename T>
class ChangeValue : public QUndoCommand {
 public:
  /// @param[in] doc        document the value lives in (outlives the command: it owns the stack)
  /// @param[in] id         command kind (CommandId)
  /// @param[in] text       undo text ("Move control point 'head'")
  /// @param[in] new_value  value redo() sets
  /// @param[in] merge_key  0: never merges; otherwise merges with the previous command of the same kind and key
  ChangeValue(Document* doc, int id, const QString& text, T new_value, int merge_key = 0,
              QUndoCommand* parent = nullptr)
      : QUndoCommand(text, parent), doc_(doc), id_(id), merge_key_(merge_key), new_(std::move(new_value)) {}

  void redo() override {
    if (!captured_) {
      old_ = get_value();
      captured_ = true;
    }
    set_value(new_);
  }
  void undo() override { set_value(old_); }
  int id() const override { return merge_key_ != 0 ? id_ : -1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = dynamic_cast<const ChangeValue<T>*>(other);
    if (!o || o->id_ != id_ || merge_key_ == 0 || o->merge_key_ != merge_key_) return false;
    new_ = o->new_;
    setText(o->text());
    if (same_value(new_, old_)) setObsolete(true);
    return true;
  }

  int merge_key() const { return merge_key_; }
  const T& old_value() const { return old_; }
  const T& new_value() const { return new_; }

 protected:
  virtual T get_value() const = 0;
  virtual void set_value(const T& value) = 0;
  Document* doc_;

 private:
  int id_;
  int merge_key_;
  bool captured_ = false;
  T old_{};
  T new_;
};

/// Changes the handle set and/or targets: C (add), R (remove) and every move of a drag (merged).
class ChangeHandleTargets final : public ChangeValue<HandleTargets> {
 public:
  ChangeHandleTargets(Document* doc, const QString& text, HandleTargets targets, int merge_key = 0)
      : ChangeValue(doc, kChangeHandleTargetsId, text, std::move(targets), merge_key) {}

 protected:
  HandleTargets get_value() const override;
  void set_value(const HandleTargets& value) override;
};

/// Changes the rotation handles (the rotate tool, pose tools; a rotate drag merged).
class ChangeRotations final : public ChangeValue<RotationTargets> {
 public:
  ChangeRotations(Document* doc, const QString& text, RotationTargets rotations, int merge_key = 0)
      : ChangeValue(doc, kChangeRotationsId, text, std::move(rotations), merge_key) {}

 protected:
  RotationTargets get_value() const override;
  void set_value(const RotationTargets& value) override;
};

/// Removes the newest step, once it has been undone, from the redo list (a cancelled gesture or dialog leaves
/// nothing behind): pushes a step that makes itself obsolete, which QUndoStack discards at once.
void drop_undone_step(QUndoStack* stack);

/// Moving the playhead away from a pose that was not keyed (Document::set_current_frame): redo poses the new
/// frame from the clip, undo returns to the old frame with the unkeyed pose (document_pose.cpp).
QUndoCommand* make_leave_unkeyed_pose(Document* doc, int from, int to, bool exact);

/// Changes the project's up axis (grid plane, camera orbit axis, exporters' conversion).
class ChangeUpAxis final : public ChangeValue<UpAxis> {
 public:
  ChangeUpAxis(Document* doc, UpAxis up);

 protected:
  UpAxis get_value() const override;
  void set_value(const UpAxis& value) override;
};

/// Turns the project's surface refinement on or off (View ▸ Refine Surface; saved as the project's "refine").
class ChangeRefineSurface final : public ChangeValue<bool> {
 public:
  ChangeRefineSurface(Document* doc, bool on);

 protected:
  bool get_value() const override;
  void set_value(const bool& value) override;
};

/// Changes the animation clip: every key / track / timing edit of the timeline (a key drag merged).
class ChangeClip final : public ChangeValue<AnimationClip> {
 public:
  ChangeClip(Document* doc, const QString& text, AnimationClip clip, int merge_key = 0)
      : ChangeValue(doc, kChangeClipId, text, std::move(clip), merge_key) {}

 protected:
  AnimationClip get_value() const override;
  void set_value(const AnimationClip& value) override;
};

/// Sets or removes the skeleton (Import skeleton…, every skeleton edit); the handles are cleared with it and
/// come back on undo. The pseudo edits follow the skeleton: with the same joint count and parents (a move, a
/// rename) the pseudo-vertex offsets are kept and per-bone δ follow their joint; otherwise the offsets are
/// dropped (another pseudo-mesh layout) and per-bone δ are kept for joints of that name. Undo restores them.
/// A non-zero `merge_key` merges the commands of one joint drag into one step.
class SetSkeleton final : public QUndoCommand {
 public:
  SetSkeleton(Document* doc, std::optional<Skeleton> skeleton, const QString& source_path, int merge_key = 0);
  void redo() override;
  void undo() override;
  int id() const override { return merge_key_ != 0 ? kSetSkeletonId : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* doc_;
  std::optional<Skeleton> new_, old_;
  QString new_path_, old_path_;
  HandleTargets old_targets_;
  RotationTargets old_rotations_;
  PseudoEdits old_pseudo_;
  int merge_key_ = 0;
  bool captured_ = false;
};

/// Changes the pseudo edits (δ, per-bone δ, pseudo-vertex offsets; a vertex drag merges by its key).
class ChangePseudoEdits final : public ChangeValue<PseudoEdits> {
 public:
  ChangePseudoEdits(Document* doc, const QString& text, PseudoEdits edits, int merge_key = 0)
      : ChangeValue(doc, kChangePseudoEditsId, text, std::move(edits), merge_key) {}

 protected:
  PseudoEdits get_value() const override;
  void set_value(const PseudoEdits& value) override;
};

}  // namespace zoo::ui
