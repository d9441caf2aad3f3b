#include "zoo/ui/viewport_tool.h"

#include <algorithm>

namespace zoo::ui {

ViewportTool* ToolManager::add(std::unique_ptr<ViewportTool> tool, int priority) {
  auto it = std::find_if(tools_.begin(), tools_.end(), [&](const Entry& e) { return e.priority < priority; });
  return tools_.insert(it, Entry{std::move(tool), priority})->tool.get();
}

void ToolManager::press(const ToolEvent& e) {
  if (active_) return;  // a second button during a gesture is ignored
  for (Entry& t : tools_)
    if (t.tool->press(e)) {
      active_ = t.tool.get();
      button_ = e.button;
      return;
    }
}

bool ToolManager::move(const ToolEvent& e) {
  if (!active_) return false;
  active_->move(e);
  return true;
}

void ToolManager::release(const ToolEvent& e) {
  if (!active_ || e.button != button_) return;
  ViewportTool* t = active_;
  active_ = nullptr;
  button_ = Qt::NoButton;
  t->release(e);
}

void ToolManager::wheel(double steps) {
  for (Entry& t : tools_)
    if (t.tool->wheel(steps)) return;
}

bool ToolManager::cancel() {
  if (!active_ || !active_->cancel()) return false;
  active_ = nullptr;  // the release that follows belongs to no gesture
  button_ = Qt::NoButton;
  return true;
}

void ToolManager::abandon() {
  for (Entry& t : tools_) t.tool->abandon();
  active_ = nullptr;
  button_ = Qt::NoButton;
}

}  // namespace zoo::ui
