#pragma once
// The viewport's built-in tools (viewport_tool.h): camera, pose drag, joint edit, pseudo-vertex edit.
#include <optional>

#include "zoo/mesh.h"
#include "zoo/ui/picking.h"
#include "zoo/ui/viewport_tool.h"

namespace zoo::ui {

/// Lowest priority, takes every press the others leave: a left click selects the joint under the cursor
/// (empty space clears); a left drag beyond 4 px orbits; a middle or Shift+left drag pans; the wheel zooms.
class CameraTool final : public ViewportTool {
 public:
  using ViewportTool::ViewportTool;
  const char* name() const override { return "camera"; }
  bool press(const ToolEvent& e) override;
  void move(const ToolEvent& e) override;
  void release(const ToolEvent& e) override;
  bool wheel(double steps) override;

 private:
  enum class Mode { PendingClick, Orbit, Pan } mode_ = Mode::PendingClick;
  QPointF press_pos_, last_pos_;
  int press_joint_ = -1;
};

/// Point mode: a left drag on a control point moves its target (the pose), one undo step per drag; the axis
/// constraint (X / Y / Z) applies and re-anchors when it changes mid-drag.
class PoseDragTool final : public ViewportTool {
 public:
  using ViewportTool::ViewportTool;
  const char* name() const override { return "pose drag"; }
  bool press(const ToolEvent& e) override;
  void move(const ToolEvent& e) override;
  void release(const ToolEvent& e) override;
  bool cancel() override;
  void abandon() override { cancel(); }
  /// The joint being dragged, -1 when none.
  int joint() const { return joint_; }
  /// The axis constraint changed: the drag continues from where the point is now.
  void reanchor();

 private:
  void finish();
  int joint_ = -1;
  int key_ = 0;
  QPointF last_pos_;
  std::optional<DragConstraint> drag_;
};

/// Edit mode: a left drag on a joint moves its REST position in the view plane (or along the axis), snapped
/// midway into the volume under the cursor unless an axis is set or Shift is held. One undo step; the rig
/// is rebuilt when it ends.
class JointEditTool final : public ViewportTool {
 public:
  using ViewportTool::ViewportTool;
  const char* name() const override { return "joint edit"; }
  bool press(const ToolEvent& e) override;
  void move(const ToolEvent& e) override;
  void release(const ToolEvent& e) override { finish(false); }
  bool cancel() override { return finish(true); }
  void abandon() override;
  bool dragging() const { return joint_ >= 0; }

 private:
  bool finish(bool cancel);
  int joint_ = -1;
  int key_ = 0;
  Vec3 start_ = Vec3::Zero();
  std::optional<DragConstraint> drag_;
};

/// Edit mode: building a skeleton by clicking. With no skeleton a click on the mesh places the root joint;
/// Ctrl+click adds a child of the selected joint. The joint lands midway into the volume under the cursor
/// (snap), or, where the ray misses the mesh, in the view plane through the selected joint.
class JointAddTool final : public ViewportTool {
 public:
  using ViewportTool::ViewportTool;
  const char* name() const override { return "add joint"; }
  bool press(const ToolEvent& e) override;
};

/// Edit mode with the pseudo mesh shown: a left drag on a pseudo vertex (no joint under the cursor) stores a
/// hand-edit offset, its on-screen displacement in the view plane. One undo step.
class PseudoVertexTool final : public ViewportTool {
 public:
  using ViewportTool::ViewportTool;
  const char* name() const override { return "pseudo-vertex edit"; }
  bool press(const ToolEvent& e) override;
  void move(const ToolEvent& e) override;
  void release(const ToolEvent& e) override { finish(false); }
  bool cancel() override { return finish(true); }
  void abandon() override;
  bool dragging() const { return vertex_ >= 0; }

 private:
  bool finish(bool cancel);
  int vertex_ = -1;
  int key_ = 0;
  Vec3 start_ = Vec3::Zero();
  std::optional<DragConstraint> drag_;
};

}  // namespace zoo::ui
