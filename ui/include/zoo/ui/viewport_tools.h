#pragma once
// The viewport's built-in tools (viewport_tool.h): camera, pose drag, joint edit, pseudo-vertex edit.
#include <optional>

#include <QString>
#include <Eigen/Geometry>

#include "zoo/mesh.h"
#include "zoo/ui/picking.h"
#include "zoo/ui/rotate_gizmo.h"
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

/// Point mode: a left drag on a joint moves its target (the pose), one undo step per drag (a joint that is not a
/// control point becomes one in the same step; a click only selects); the axis constraint (X / Y / Z) applies
/// and re-anchors when it changes mid-drag.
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
  void finish(bool keep);
  int joint_ = -1;
  int key_ = 0;  // 0 until the drag moved (a click only selects)
  QPointF press_pos_, last_pos_;
  std::optional<DragConstraint> drag_;
};

/// Rotate mode (Shift+R): the gizmo (rotate_gizmo.h) on the selected joint; a left drag on a ring turns the
/// joint's subtree about that axis (the view ring: about the view direction), one undo step; a click on
/// another joint selects it; elsewhere the camera tool takes the press. Numeric entry as in Blender's R X 90:
/// with the viewport focused, typing a number (digits, '-', '.', Backspace) rotates live about the axis
/// constraint (X / Y / Z; none: the view direction); Enter applies it, Esc cancels.
class RotateTool final : public ViewportTool {
 public:
  using ViewportTool::ViewportTool;
  const char* name() const override { return "rotate"; }
  bool press(const ToolEvent& e) override;
  void move(const ToolEvent& e) override;
  void release(const ToolEvent& e) override { finish(true); }
  bool cancel() override;
  void abandon() override;

  /// The gizmo for the current selection (Rotate mode, a joint that can rotate), or nullopt.
  std::optional<RotateGizmo> gizmo() const;
  /// The ring being dragged or typed about (nullopt: none).
  std::optional<Axis> active_ring() const { return active_; }
  /// Hover feedback: the ring under the cursor (set by the viewport's mouse moves).
  void hover(const QPointF& p);
  std::optional<Axis> hovered_ring() const { return hovered_; }

  // numeric entry
  /// A key pressed in the viewport in Rotate mode: true if numeric entry used it.
  bool key(int key, const QString& text);
  /// True while a typed rotation is being entered.
  bool typing() const { return typing_; }
  /// What has been typed so far ("-45.5").
  const QString& typed() const { return typed_; }
  /// The axis constraint changed: a typed rotation turns about the new axis.
  void axis_changed();

 private:
  bool begin(int joint, Axis ring);
  void apply_angle(double radians);
  void finish(bool keep);
  void update_typed();
  int joint_ = -1;
  int key_ = 0;
  std::optional<Axis> active_, hovered_;
  Eigen::Quaterniond start_ = Eigen::Quaterniond::Identity();
  QPointF press_pos_;
  bool typing_ = false;
  QString typed_;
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
