#pragma once
// Every key and mouse binding of the editor, in one table: the Help ▸ Keyboard shortcuts dialog lists it and
// the tests check that the viewport implements each entry. The first rows are the original prototype's
// (report Table 1), exactly.
#include <QString>
#include <vector>

namespace zoo::ui {

struct KeyBinding {
  QString input;   ///< "B", "Mouse click", "Ctrl+Z"
  QString action;  ///< what it does
  bool original;   ///< true: from the original's Table 1
};

const std::vector<KeyBinding>& key_bindings();

}  // namespace zoo::ui
