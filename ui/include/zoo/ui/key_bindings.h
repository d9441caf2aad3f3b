#pragma once
// The editor's key table: every action with its key(s), its menu and its help text, declared ONCE here.
// The QActions (action_manager.h), the menus, the Help ▸ Keyboard shortcuts dialog and the viewport's own
// key handling are all made from it; ui_viewport_test presses every key of the table and checks that it
// triggers its action. The original prototype's controls (report, Table 1: the mouse, B C M R T X Y Z) keep
// their meaning and come first in the dialog.
//
// Scope says who carries the action's behaviour:
//  - Viewport: `run` below, on the viewport (and through it the document and the editor state). A viewport
//    without a main window (tests, embedding) handles these keys itself from this table.
//  - Window: the main window connects it (files, dialogs, docks, the rig).
//  - Timeline: the timeline panel connects it (playback, keys).
// Mouse gestures and keys a focused panel handles itself are not actions; gesture_bindings() lists them for
// the dialog.
#include <QKeySequence>
#include <QString>
#include <string_view>
#include <vector>

namespace zoo::ui {

class Viewport;

enum class ActionScope { Window, Viewport, Timeline };

struct ActionSpec {
  const char* id;                  ///< QAction object name, e.g. "actionShowSurface"
  const char* text;                ///< menu text (untranslated; action_text() translates it)
  std::vector<QKeySequence> keys;  ///< shortcuts, first = primary; empty: none
  const char* menu;                ///< menu path, "&View" or "&Edit/&Animation"; nullptr: in no menu
  int section;                     ///< a separator goes between consecutive entries of a menu with different sections
  const char* help;                ///< what it does (status tip and the dialog's text); nullptr: not listed
  const char* input = nullptr;     ///< the dialog's input column when not the keys ("X / Y / Z": one row for three)
  bool original = false;           ///< one of the original's Table 1 controls
  bool checkable = false;
  ActionScope scope = ActionScope::Window;
  void (*run)(Viewport&) = nullptr;  ///< Viewport scope: what it does
};

/// Every action of the editor, in menu order.
const std::vector<ActionSpec>& action_table();
/// The action with object name `id`, or nullptr.
const ActionSpec* find_action(std::string_view id);
/// The Viewport-scope action bound to `key` (modifiers included), or nullptr.
const ActionSpec* viewport_action_for_key(const QKeySequence& key);
/// Translated menu text / help of an action.
QString action_text(const ActionSpec& a);
QString action_help(const ActionSpec& a);

/// One row of the Help ▸ Keyboard shortcuts dialog.
struct KeyBinding {
  QString input;   ///< "B", "Mouse click", "Ctrl+Z"
  QString action;  ///< what it does
  bool original;   ///< true: from the original's Table 1
};

/// Mouse gestures and panel-local keys (not actions): the dialog's rows that action_table() cannot give.
const std::vector<KeyBinding>& gesture_bindings();
/// The dialog's rows: the original's controls first (gestures, then keys), then every other action with a
/// key in table order, then the other gestures. Actions sharing an `input` are one row.
const std::vector<KeyBinding>& key_bindings();

}  // namespace zoo::ui
