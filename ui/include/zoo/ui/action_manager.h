#pragma once
// QActions and menus made from the key table (key_bindings.h): one place turns an ActionSpec into a QAction
// (object name, text, shortcuts, tips, checkable) and the table's menu paths into a menu bar.
#include <QString>
#include <functional>
#include <map>

#include "zoo/ui/key_bindings.h"

class QAction;
class QMenu;
class QMenuBar;
class QWidget;

namespace zoo::ui {

class Viewport;

/// Gives `a` the spec's object name, shortcuts, tips and checkability (and its text if `set_text`).
void apply_action_spec(QAction* a, const ActionSpec& spec, bool set_text = true);
/// A new QAction for `spec`, owned by and added to `owner` (its shortcuts work window-wide). A Viewport-scope
/// spec is connected to its `run` on `viewport` when one is given.
QAction* make_action(const ActionSpec& spec, QWidget* owner, Viewport* viewport = nullptr);
/// The QAction of every spec of `scope`, made by make_action, by id.
std::map<QString, QAction*> make_actions(ActionScope scope, QWidget* owner, Viewport* viewport = nullptr);
/// Menus (and submenus) for every spec with a menu path, in table order, a separator between sections;
/// `lookup` finds the QAction of an id (nullptr: left out). Returns the menus by path ("&Edit/&Animation").
std::map<QString, QMenu*> build_menus(QMenuBar* bar, const std::function<QAction*(const char* id)>& lookup);

}  // namespace zoo::ui
