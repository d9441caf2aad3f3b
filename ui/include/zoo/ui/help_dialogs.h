#pragma once
// The Help menu's dialogs: the keyboard shortcuts (rows from the key table, key_bindings.h) and About.
#include <QString>

class QWidget;

namespace zoo::ui {

/// Help ▸ Keyboard Shortcuts: a non-modal table of every key and mouse binding ("ShortcutsDialog").
void show_shortcuts_dialog(QWidget* parent);
/// Help ▸ About: versions of ZooWorld, the pose engine `engine`, OpenGL (`gl_info`) and Qt.
void show_about_dialog(QWidget* parent, const QString& engine, const QString& gl_info);

}  // namespace zoo::ui
