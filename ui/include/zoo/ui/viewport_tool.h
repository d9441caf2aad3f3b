#pragma once
// Interaction tools of the viewport (the Tiled pattern: AbstractTool + ToolManager). The viewport forwards
// its mouse events to a ToolManager; on a button press the manager offers the press to its tools in
// priority order, and the first that takes it receives the moves until the button is released (or Esc
// cancels it). Every gesture is one tool: camera (orbit, pan, zoom, click-select), pose drag (a control
// point), joint edit (a rest position, snapped to the volume) and pseudo-vertex edit. A new tool (a rotate
// gizmo, a weight brush) is one more class: insert it with ToolManager::add before the tools it must win over.
#include <QCursor>
#include <QPointF>
#include <memory>
#include <vector>

namespace zoo::ui {

class Viewport;

/// One mouse event as the tools see it: position in logical pixels, the button, the modifiers.
struct ToolEvent {
  QPointF pos;
  Qt::MouseButton button = Qt::NoButton;
  Qt::KeyboardModifiers modifiers = Qt::NoModifier;
  bool shift() const { return modifiers & Qt::ShiftModifier; }
};

class ViewportTool {
 public:
  explicit ViewportTool(Viewport* view) : view_(view) {}
  virtual ~ViewportTool() = default;
  ViewportTool(const ViewportTool&) = delete;
  ViewportTool& operator=(const ViewportTool&) = delete;

  /// Short name, e.g. "pose drag" (the status bar and the docs use it).
  virtual const char* name() const = 0;
  /// A button was pressed and no tool is active: true takes the gesture (then move / release follow).
  virtual bool press(const ToolEvent& e) = 0;
  virtual void move(const ToolEvent& e) {}
  virtual void release(const ToolEvent& e) {}
  /// Esc during the gesture: undo what it did so far. False when there is nothing to cancel (Esc then
  /// clears the selection and the gesture goes on).
  virtual bool cancel() { return false; }
  /// The document was replaced: forget the gesture without touching the (new) document.
  virtual void abandon() {}
  /// Wheel steps (120ths of a notch / 120) over the viewport; true if used.
  virtual bool wheel(double steps) { return false; }

 protected:
  Viewport* view_;
};

class ToolManager {
 public:
  /// Adds `tool` with a priority: higher ones are offered a press first.
  ViewportTool* add(std::unique_ptr<ViewportTool> tool, int priority);
  /// Typed access (tests, the viewport's queries), nullptr when no tool of type T is registered.
  template <class T>
  T* find() const {
    for (const auto& e : tools_)
      if (auto* t = dynamic_cast<T*>(e.tool.get())) return t;
    return nullptr;
  }

  void press(const ToolEvent& e);
  /// Returns false when no tool is active (the viewport then does the hover feedback).
  bool move(const ToolEvent& e);
  void release(const ToolEvent& e);
  void wheel(double steps);
  /// Esc: cancels the active tool's gesture; false if there was none to cancel.
  bool cancel();
  void abandon();
  ViewportTool* active() const { return active_; }

 private:
  struct Entry {
    std::unique_ptr<ViewportTool> tool;
    int priority;
  };
  std::vector<Entry> tools_;
  ViewportTool* active_ = nullptr;
  Qt::MouseButton button_ = Qt::NoButton;
};

}  // namespace zoo::ui
