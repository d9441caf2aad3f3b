#include "zoo/ui/key_bindings.h"

#include <QCoreApplication>

namespace zoo::ui {

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> table = [] {
    auto tr = [](const char* s) { return QCoreApplication::translate("zoo::ui::keys", s); };
    return std::vector<KeyBinding>{
        {tr("Mouse click"), tr("Select a skeleton point (nearest joint within 8 px; empty space clears)"), true},
        {tr("Mouse move (left drag)"), tr("Camera mode: orbit the camera. Point mode: move the control point under the cursor"), true},
        {tr("B"), tr("Show / hide the surface mesh (skeleton-only view)"), true},
        {tr("C"), tr("Make the selected point a control point (handle)"), true},
        {tr("M"), tr("Switch the mouse between camera and point movement"), true},
        {tr("R"), tr("Remove the selected control point"), true},
        {tr("T"), tr("Make the surface mesh transparent (again: opaque)"), true},
        {tr("X / Y / Z"), tr("Constrain point movement to that axis; press again for a free view-plane drag"), true},
        {tr("Middle drag, Shift+left drag"), tr("Pan the camera"), false},
        {tr("Wheel"), tr("Zoom"), false},
        {tr("F"), tr("Frame all"), false},
        {tr("W"), tr("Wireframe overlay"), false},
        {tr("K"), tr("Show / hide the skeleton"), false},
        {tr("G"), tr("Show / hide the ground grid"), false},
        {tr("H"), tr("Heat map: colour the surface by the selected bone's skin weights (blue 0 → red 1)"), false},
        {tr("P"), tr("Show / hide the rig's pseudo mesh (wireframe, joint centres in orange)"), false},
        {tr("E"), tr("Add a child joint to the selected joint (extrude); the rig is rebuilt in the background"), false},
        {tr("Delete"), tr("Delete the selected joint (its children go to its parent)"), false},
        {tr("F2"), tr("Rename the selected joint"), false},
        {tr("Tab"), tr("Skeleton edit mode on / off: dragging a joint moves its rest position (snapped midway "
                       "between the front and back surface under the cursor); with P, dragging a pseudo vertex "
                       "moves it by hand"), false},
        {tr("Shift (while dragging a joint)"), tr("Edit mode: no snap to volume, the joint stays in the view plane"), false},
        {tr("Drag in the joint tree"), tr("Reparent: drop a joint onto its new parent (also Edit ▸ Set Parent…)"), false},
        {tr("Esc"), tr("Clear the selection / cancel the drag in progress"), false},
        {tr("Space"), tr("Timeline: play / pause (at the clip's fps; frames are skipped when posing cannot keep up)"), false},
        {tr("I"), tr("Timeline: key the selected control point at the current frame"), false},
        {tr("Shift+I"), tr("Timeline: key all control points at the current frame"), false},
        {tr(", / ."), tr("Timeline: jump to the previous / next key (of the selected joint's track, else of any)"), false},
        {tr("Delete (timeline focused)"), tr("Delete the selected keys"), false},
        {tr("Ctrl+C / Ctrl+V (timeline focused)"), tr("Copy the selected keys / paste them at the current frame"), false},
        {tr("Timeline mouse"), tr("Drag the ruler to scrub; click / Shift+click / box-select keys; drag keys to move them; right-click: interpolation"), false},
        {tr("Ctrl+Z"), tr("Undo (a whole drag is one step)"), false},
        {tr("Ctrl+Shift+Z, Ctrl+Y"), tr("Redo"), false},
        {tr("Ctrl+N"), tr("New from mesh…"), false},
        {tr("Ctrl+O"), tr("Open…"), false},
        {tr("Ctrl+S"), tr("Save"), false},
        {tr("Ctrl+Shift+S"), tr("Save As…"), false},
        {tr("Ctrl+I"), tr("Import skeleton…"), false},
        {tr("Cancel (status bar)"), tr("Stop building the rig (it is built in the background after a skeleton change)"), false},
        {tr("Ctrl+Q"), tr("Quit"), false},
        {tr("F1"), tr("This list of keys"), false},
    };
  }();
  return table;
}

}  // namespace zoo::ui
