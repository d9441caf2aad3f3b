#include "zoo/ui/key_bindings.h"

#include <QCoreApplication>
#include <QStringList>
#include <algorithm>

#include "zoo/ui/document.h"
#include "zoo/ui/viewport.h"

namespace zoo::ui {
namespace {

constexpr const char* kContext = "zoo::ui::keys";
using K = QKeySequence;

void toggle_display(Viewport& v, bool DisplaySettings::*field) {
  DisplaySettings d = v.document()->display();
  d.*field = !(d.*field);
  v.document()->set_display(d);
}

// The table is laid out one action per row, by hand: clang-format would put every field on a line of its own.
// clang-format off
std::vector<ActionSpec> make_table() {
  const auto V = ActionScope::Viewport, T = ActionScope::Timeline;
  return {
      // ---- File ----
      {"actionNewFromMesh", "&New from Mesh…", {K(Qt::CTRL | Qt::Key_N)}, "&File", 0,
       "New document from a mesh file (OFF, OBJ, PLY, STL, glTF, FBX, …)"},
      {"actionOpen", "&Open…", {K(Qt::CTRL | Qt::Key_O)}, "&File", 0, "Open a project (.zoo) or a mesh"},
      {"actionSave", "&Save", {K(Qt::CTRL | Qt::Key_S)}, "&File", 1,
       "Save the project (.zoo: mesh reference, skeleton, pose, animation, cached skin weights)"},
      {"actionSaveAs", "Save &As…", {K(Qt::CTRL | Qt::SHIFT | Qt::Key_S)}, "&File", 1,
       "Save the project under a new name"},
      {"actionImportSkeleton", "&Import Skeleton…", {K(Qt::CTRL | Qt::Key_I)}, "&File", 2,
       "Import a skeleton in the original's text format or Pinocchio's skeleton.out"},
      {"actionExportSkeleton", "E&xport Skeleton…", {}, "&File", 2,
       "Write the skeleton in the original's text format"},
      {"actionImportWeights", "Import &Weights (attachment.out)…", {}, "&File", 2,
       "Replace the skin weights by Pinocchio's attachment.out (one line per vertex, one weight per bone; one undo step)"},
      {"actionExportWeights", "Export W&eights (attachment.out)…", {}, "&File", 2,
       "Write the skin weights as Pinocchio's attachment.out (one line per vertex, one weight per bone)"},
      {"actionExport", "&Export…", {K(Qt::CTRL | Qt::Key_E)}, "&File", 2,
       "Export the animation: glTF 2.0 (.glb, .gltf), FBX, or an OBJ / PLY sequence"},
      {"actionQuit", "&Quit", {K(Qt::CTRL | Qt::Key_Q)}, "&File", 3, "Quit"},

      // ---- Edit ----
      {"actionUndo", "&Undo", {K(Qt::CTRL | Qt::Key_Z)}, "&Edit", 0, "Undo (a whole drag is one step)"},
      {"actionRedo", "&Redo", {K(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), K(Qt::CTRL | Qt::Key_Y)}, "&Edit", 0, "Redo"},
      {"actionAddHandle", "Make &Control Point", {K(Qt::Key_C)}, "&Edit", 1,
       "Make the selected point a control point (handle)", nullptr, true, false, V,
       [](Viewport& v) { v.document()->add_handle(v.document()->selected_joint()); }},
      {"actionRemoveHandle", "&Remove Control Point", {K(Qt::Key_R)}, "&Edit", 1,
       "Remove the selected control point", nullptr, true, false, V,
       [](Viewport& v) { v.document()->remove_handle(v.document()->selected_joint()); }},
      {"actionClearSelection", "Clear Selection / Cancel Drag", {K(Qt::Key_Escape)}, "&Edit", 1,
       "Clear the selection / cancel the drag in progress", nullptr, false, false, V,
       [](Viewport& v) { v.escape(); }},
      {"actionExtrudeJoint", "Add &Child Joint", {K(Qt::Key_E)}, "&Edit", 2,
       "Add a child joint to the selected joint (extrude); the rig is rebuilt in the background", nullptr, false,
       false, V, [](Viewport& v) { v.document()->extrude_joint(v.document()->selected_joint()); }},
      {"actionDeleteJoint", "&Delete Joint", {K(Qt::Key_Delete)}, "&Edit", 2,
       "Delete the selected joint (its children go to its parent)", "Delete", false, false, V,
       [](Viewport& v) { v.document()->delete_joint(v.document()->selected_joint()); }},
      {"actionRenameJoint", "Re&name Joint…", {K(Qt::Key_F2)}, "&Edit", 2, "Rename the selected joint"},
      {"actionSetParent", "Set &Parent…", {}, "&Edit", 2,
       "Choose a new parent for the selected joint (or drag it onto another joint in the joint tree)"},
      {"actionRebuildRig", "Re&build Rig", {}, "&Edit", 2,
       "Build the pseudo mesh and the skin weights again, in the background"},
      {"actionEditMode", "Skeleton &Edit Mode", {K(Qt::Key_Tab)}, "&Edit", 3,
       "Skeleton edit mode on / off: dragging a joint moves its rest position (snapped midway between the front "
       "and back surface under the cursor); with P, dragging a pseudo vertex moves it by hand",
       nullptr, false, true, V, [](Viewport& v) { v.document()->toggle_edit_mode(); }},
      {"actionSnapToVolume", "S&nap Joints to Volume", {}, "&Edit", 3,
       "A moved joint lands midway between the front and back surface under the cursor (hold Shift while "
       "dragging to place it freely in the view plane)",
       nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_snap_to_volume(!v.document()->snap_to_volume()); }},
      {"actionUpY", "Y Up", {}, "&Edit/&Up Axis", 4, "The mesh's up axis is +Y", nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_up_axis(UpAxis::Y); }},
      {"actionUpZ", "Z Up", {}, "&Edit/&Up Axis", 4, "The mesh's up axis is +Z", nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_up_axis(UpAxis::Z); }},
      {"actionUpNegY", "-Y Up", {}, "&Edit/&Up Axis", 4,
       "The mesh's up axis is -Y (a mesh lying upside down, legs along +Y)", nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_up_axis(UpAxis::NegY); }},
      {"actionUpNegZ", "-Z Up", {}, "&Edit/&Up Axis", 4, nullptr, nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_up_axis(UpAxis::NegZ); }},
      {"actionUpX", "X Up", {}, "&Edit/&Up Axis", 4, nullptr, nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_up_axis(UpAxis::X); }},
      {"actionUpNegX", "-X Up", {}, "&Edit/&Up Axis", 4, nullptr, nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_up_axis(UpAxis::NegX); }},
      {"actionPlayPause", "Play / Pause", {K(Qt::Key_Space)}, "&Edit/&Animation", 5,
       "Timeline: play / pause (at the clip's fps; frames are skipped when posing cannot keep up)", nullptr,
       false, false, T},
      {"actionInsertKey", "Key Selected Control Point", {K(Qt::Key_I)}, "&Edit/&Animation", 5,
       "Timeline: key the selected control point at the current frame", nullptr, false, false, T},
      {"actionInsertKeyAll", "Key All Control Points", {K(Qt::SHIFT | Qt::Key_I)}, "&Edit/&Animation", 5,
       "Timeline: key all control points at the current frame", nullptr, false, false, T},
      {"actionPreviousKey", "Previous Key", {K(Qt::Key_Comma)}, "&Edit/&Animation", 5,
       "Timeline: jump to the previous / next key (of the selected joint's track, else of any)", ", / .", false,
       false, T},
      {"actionNextKey", "Next Key", {K(Qt::Key_Period)}, "&Edit/&Animation", 5,
       "Timeline: jump to the previous / next key (of the selected joint's track, else of any)", ", / .", false,
       false, T},
      {"actionAutoKey", "&Auto-Key", {K(Qt::Key_N)}, "&Edit/&Animation", 5,
       "Auto-key (record): every pose change keys what it changed at the current frame; off: an unkeyed change "
       "turns its row and the frame number orange",
       nullptr, false, true, V, [](Viewport& v) { v.document()->set_auto_key(!v.document()->auto_key()); }},
      {"actionGenerateGait", "Generate &Gait…", {K(Qt::CTRL | Qt::Key_G)}, "&Edit/&Animation", 6,
       "Generate a walk, amble, trot, pace, canter, gallop or bound from the skeleton's legs, as ordinary keys "
       "(live preview; one undo step)"},

      // ---- Skeleton (authoring: skeleton_edit.h; X-mirror pairs .L / .R twins) ----
      {"actionSubdivideBone", "S&ubdivide Bone", {K(Qt::SHIFT | Qt::Key_E)}, "&Skeleton", 0,
       "Insert a joint halfway along the bone that ends at the selected joint", nullptr, false, false, V,
       [](Viewport& v) { v.document()->subdivide_bone(v.document()->selected_joint()); }},
      {"actionDeleteSubtree", "Delete Joint and C&hildren", {K(Qt::SHIFT | Qt::Key_Delete)}, "&Skeleton", 0,
       "Delete the selected joint and everything below it", nullptr, false, false, V,
       [](Viewport& v) { v.document()->delete_subtree(v.document()->selected_joint()); }},
      {"actionXMirror", "&X-Mirror Editing", {K(Qt::SHIFT | Qt::Key_X)}, "&Skeleton", 1,
       "Mirror editing: moving, adding or deleting a .L joint does the same to its .R twin (across the mesh's "
       "symmetry plane)",
       nullptr, false, true, V, [](Viewport& v) { v.document()->set_x_mirror(!v.document()->x_mirror()); }},
      {"actionSymmetrize", "&Symmetrize", {K(Qt::CTRL | Qt::SHIFT | Qt::Key_M)}, "&Skeleton", 1,
       "Create (or move) the other side's joints as the mirror image of the side with more joints", nullptr,
       false, false, V, [](Viewport& v) { v.document()->symmetrize(); }},
      {"actionTemplateQuadruped", "&Quadruped", {}, "&Skeleton/New from &Template", 2,
       "Replace the skeleton by a template scaled to the mesh along the up and forward axes, snapped inside",
       nullptr, false, false, V, [](Viewport& v) { v.document()->new_from_template(SkeletonTemplate::Quadruped); }},
      {"actionTemplateQuadrupedNoTail", "Quadruped without &Tail", {}, "&Skeleton/New from &Template", 2, nullptr,
       nullptr, false, false, V,
       [](Viewport& v) { v.document()->new_from_template(SkeletonTemplate::QuadrupedNoTail); }},
      {"actionTemplateBiped", "&Biped", {}, "&Skeleton/New from &Template", 2, nullptr, nullptr, false, false, V,
       [](Viewport& v) { v.document()->new_from_template(SkeletonTemplate::Biped); }},
      {"actionTemplateBird", "Bi&rd", {}, "&Skeleton/New from &Template", 2, nullptr, nullptr, false, false, V,
       [](Viewport& v) { v.document()->new_from_template(SkeletonTemplate::Bird); }},
      {"actionTemplateChain", "&Snake / Tail Chain", {}, "&Skeleton/New from &Template", 2, nullptr, nullptr, false,
       false, V, [](Viewport& v) { v.document()->new_from_template(SkeletonTemplate::Chain); }},
      {"actionAutoSkeleton", "&Automatic Skeleton", {K(Qt::CTRL | Qt::SHIFT | Qt::Key_A)}, "&Skeleton", 2,
       "Build a skeleton from the mesh's shape (curve skeleton, body plan, named joints), in the background"},
      {"actionForwardPX", "+X", {}, "&Skeleton/&Forward Axis", 3, "Where the animal's head points (templates, side names)",
       nullptr, false, true, V, [](Viewport& v) { v.document()->set_forward_axis(0); }},
      {"actionForwardNX", "-X", {}, "&Skeleton/&Forward Axis", 3, nullptr, nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_forward_axis(1); }},
      {"actionForwardPY", "+Y", {}, "&Skeleton/&Forward Axis", 3, nullptr, nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_forward_axis(2); }},
      {"actionForwardNY", "-Y", {}, "&Skeleton/&Forward Axis", 3, nullptr, nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_forward_axis(3); }},
      {"actionForwardPZ", "+Z", {}, "&Skeleton/&Forward Axis", 3, nullptr, nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_forward_axis(4); }},
      {"actionForwardNZ", "-Z", {}, "&Skeleton/&Forward Axis", 3, nullptr, nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_forward_axis(5); }},
      {"actionCheckSkeleton", "&Check Against Mesh", {}, "&Skeleton", 4,
       "Report the joints and bones that lie outside the mesh (they are drawn red)", nullptr, false, false, V,
       [](Viewport& v) { v.report_skeleton_fit(true); }},

      // ---- Pose (document_pose.cpp) ----
      {"actionRotateTool", "&Rotate Tool", {K(Qt::SHIFT | Qt::Key_R)}, "&Pose", 0,
       "Rotate mode: drag a ring of the gizmo on the selected joint to turn its subtree about X / Y / Z or the view "
       "axis; or type an angle (X / Y / Z pick the axis, Enter applies, Esc cancels). Again: back to Point mode",
       nullptr, false, true, V,
       [](Viewport& v) {
         Document* d = v.document();
         d->set_mouse_mode(d->mouse_mode() == MouseMode::Rotate ? MouseMode::Point : MouseMode::Rotate);
       }},
      {"actionCopyPose", "&Copy Pose", {K(Qt::CTRL | Qt::SHIFT | Qt::Key_C)}, "&Pose", 1,
       "Copy the pose of every control point and rotated joint", nullptr, false, false, V,
       [](Viewport& v) { v.document()->copy_pose(false); }},
      {"actionPastePose", "&Paste Pose", {K(Qt::CTRL | Qt::SHIFT | Qt::Key_V)}, "&Pose", 1,
       "Paste the copied pose (the joints become control points)", nullptr, false, false, V,
       [](Viewport& v) { v.document()->paste_pose(false); }},
      {"actionPastePoseMirrored", "Paste Pose &Mirrored", {K(Qt::CTRL | Qt::ALT | Qt::Key_V)}, "&Pose", 1,
       "Paste the copied pose onto the other side: .L ↔ .R, reflected across the mesh's symmetry plane", nullptr,
       false, false, V, [](Viewport& v) { v.document()->paste_pose(true); }},
      {"actionResetSelectedPose", "Reset &Selected to Rest", {K(Qt::ALT | Qt::Key_R)}, "&Pose", 2,
       "The selected joint back to rest: its control point at its rest position, its rotation cleared", nullptr,
       false, false, V, [](Viewport& v) { v.document()->reset_pose_of(true); }},
      {"actionResetAllPose", "Reset &All to Rest", {K(Qt::SHIFT | Qt::ALT | Qt::Key_R)}, "&Pose", 2,
       "Every control point back to its rest position, every rotation cleared", nullptr, false, false, V,
       [](Viewport& v) { v.document()->reset_pose_of(false); }},
      {"actionSelectMirror", "Select &Mirror Joint", {K(Qt::ALT | Qt::Key_M)}, "&Pose", 3,
       "Select the selected joint's .L / .R twin", nullptr, false, false, V,
       [](Viewport& v) { v.document()->select_mirror(); }},

      // ---- Weights (weight paint mode: weight_paint_tool.h; the tools: weights_controller.h) ----
      {"actionWeightPaint", "&Weight Paint Mode", {K(Qt::SHIFT | Qt::Key_W)}, "&Weights", 0,
       "Weight paint mode: a left drag on the surface paints the selected bone's weights (heat map on; Alt+drag "
       "orbits; brush settings in the Weight Paint panel; one stroke = one undo step)",
       nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_weight_paint_mode(!v.document()->weight_paint_mode()); }},
      {"actionBrushSmaller", "Brush S&maller", {K(Qt::Key_BracketLeft)}, "&Weights", 0,
       "Weight paint: brush radius smaller / bigger (by 1/6)", "[ / ]", false, false, V,
       [](Viewport& v) {
         WeightPaintSettings s = v.document()->weight_paint_settings();
         s.radius_px /= 1.2;
         s.radius_world /= 1.2;
         v.document()->set_weight_paint_settings(s);
       }},
      {"actionBrushBigger", "Brush &Bigger", {K(Qt::Key_BracketRight)}, "&Weights", 0,
       "Weight paint: brush radius smaller / bigger (by 1/6)", "[ / ]", false, false, V,
       [](Viewport& v) {
         WeightPaintSettings s = v.document()->weight_paint_settings();
         s.radius_px *= 1.2;
         s.radius_world *= 1.2;
         v.document()->set_weight_paint_settings(s);
       }},
      {"actionLockBone", "&Lock Selected Bone", {K(Qt::Key_L)}, "&Weights", 0,
       "Lock / unlock the selected bone's weights: the brush and the weight tools leave them as they are", nullptr,
       false, true, V,
       [](Viewport& v) {
         Document* d = v.document();
         if (const int b = d->heat_bone(); b >= 0) d->set_bone_locked(b, !d->bone_locked(b));
       }},
      {"actionWeightNormalize", "&Normalize All", {}, "&Weights", 1,
       "Every vertex's weights rescaled to sum to 1 (locked bones kept), at most K influences"},
      {"actionWeightLimit", "&Limit Total", {}, "&Weights", 1,
       "At most K influences per vertex: the smallest unlocked ones are dropped and the rest renormalised"},
      {"actionWeightClean", "&Clean", {}, "&Weights", 1,
       "Drop unlocked influences below ε and renormalise (a vertex keeps its largest)"},
      {"actionWeightSmooth", "&Smooth Selected Bone", {}, "&Weights", 2,
       "A few Laplacian steps on the selected bone's weights over the surface; the other bones make room"},
      {"actionWeightMirror", "&Mirror All Weights", {}, "&Weights", 2,
       "The other side takes this side's weights with .L ↔ .R twins (across the mesh's symmetry plane)"},
      {"actionWeightRecompute", "&Recompute Bone Heat for Selected", {}, "&Weights", 2,
       "Bone heat for the selected bone (with X-mirror: and its twin) only; the other bones rescaled (in the "
       "background)"},

      // ---- View ----
      {"actionShowSurface", "Show &Surface", {K(Qt::Key_B)}, "&View", 0,
       "Show / hide the surface mesh (skeleton-only view)", nullptr, true, true, V,
       [](Viewport& v) { v.document()->toggle_surface(); }},
      {"actionTransparent", "&Transparent Surface", {K(Qt::Key_T)}, "&View", 0,
       "Make the surface mesh transparent (again: opaque)", nullptr, true, true, V,
       [](Viewport& v) { v.document()->toggle_transparent(); }},
      {"actionWireframe", "&Wireframe", {K(Qt::Key_W)}, "&View", 0, "Wireframe overlay", nullptr, false, true, V,
       [](Viewport& v) { v.document()->toggle_wireframe(); }},
      {"actionShowSkeleton", "S&keleton", {K(Qt::Key_K)}, "&View", 0, "Show / hide the skeleton", nullptr, false,
       true, V, [](Viewport& v) { v.document()->toggle_skeleton(); }},
      {"actionShowGrid", "&Ground Grid", {K(Qt::Key_G)}, "&View", 0, "Show / hide the ground grid", nullptr, false,
       true, V, [](Viewport& v) { v.document()->toggle_grid(); }},
      {"actionSkeletonInFront", "Skeleton &in Front", {}, "&View", 0,
       "Draw the parts of the skeleton hidden by the surface faded on top", nullptr, false, true, V,
       [](Viewport& v) { toggle_display(v, &DisplaySettings::skeleton_in_front); }},
      {"actionHeatMap", "&Heat Map of the Selected Bone", {K(Qt::Key_H)}, "&View", 0,
       "Heat map: colour the surface by the selected bone's skin weights (blue 0 → red 1)", nullptr, false, true,
       V, [](Viewport& v) { v.document()->toggle_heat_map(); }},
      {"actionShowPseudoMesh", "&Pseudo Mesh", {K(Qt::Key_P)}, "&View", 0,
       "Show / hide the rig's pseudo mesh (wireframe, joint centres in orange)", nullptr, false, true, V,
       [](Viewport& v) { v.document()->toggle_pseudo_mesh(); }},
      {"actionOnionSkin", "&Onion Skin", {K(Qt::Key_O)}, "&View", 0,
       "Onion skin: ghosts of the skeleton at frames before (red) and after (blue) the current one, as the clip "
       "poses them (View ▸ Onion Skin Settings: how many, how far apart)",
       nullptr, false, true, V, [](Viewport& v) { v.document()->toggle_onion_skin(); }},
      {"actionOnionSettings", "Onion Skin Se&ttings…", {}, "&View", 0,
       "How many ghosts before and after the current frame, and how many frames apart"},
      {"actionRefineSurface", "&Refine Surface", {}, "&View", 0,
       "Refine the skinned surface by whole-surface ARAP where skinning is weakest, the joints (a project setting: "
       "as many iterations as fit in a frame while dragging, converged when the drag stops; glTF / FBX exports "
       "stay skinned)",
       nullptr, false, true, V, [](Viewport& v) { v.document()->set_refine_surface(!v.document()->refine_surface()); }},
      {"actionModeCamera", "Camera", {}, "&View/&Mouse Mode", 1, "Mouse moves the camera (M switches)", nullptr,
       false, true, V, [](Viewport& v) { v.document()->set_mouse_mode(MouseMode::Camera); }},
      {"actionModePoint", "Point", {}, "&View/&Mouse Mode", 1,
       "Mouse moves the control point under the cursor (M switches)", nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_mouse_mode(MouseMode::Point); }},
      {"actionModeRotate", "Rotate", {}, "&View/&Mouse Mode", 1,
       "Mouse turns the selected joint with the rotate gizmo (Shift+R)", nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_mouse_mode(MouseMode::Rotate); }},
      {"actionToggleMode", "Switch &Mouse Mode", {K(Qt::Key_M)}, "&View/&Mouse Mode", 2,
       "Switch the mouse between camera and point movement", nullptr, true, false, V,
       [](Viewport& v) { v.document()->toggle_mouse_mode(); }},
      {"actionAxisFree", "Free", {}, "&View/Movement &Axis", 1,
       "Free drag in the view plane (press the active axis key again)", nullptr, false, true, V,
       [](Viewport& v) { v.document()->set_axis(Axis::None); }},
      {"actionAxisX", "X", {K(Qt::Key_X)}, "&View/Movement &Axis", 1,
       "Constrain point movement to that axis; press again for a free view-plane drag", "X / Y / Z", true, true, V,
       [](Viewport& v) { v.document()->toggle_axis(Axis::X); }},
      {"actionAxisY", "Y", {K(Qt::Key_Y)}, "&View/Movement &Axis", 1,
       "Constrain point movement to that axis; press again for a free view-plane drag", "X / Y / Z", true, true, V,
       [](Viewport& v) { v.document()->toggle_axis(Axis::Y); }},
      {"actionAxisZ", "Z", {K(Qt::Key_Z)}, "&View/Movement &Axis", 1,
       "Constrain point movement to that axis; press again for a free view-plane drag", "X / Y / Z", true, true, V,
       [](Viewport& v) { v.document()->toggle_axis(Axis::Z); }},
      {"actionFrameAll", "&Frame All", {K(Qt::Key_F)}, "&View", 2, "Frame all: fit the whole model in the view",
       nullptr, false, false, V, [](Viewport& v) { v.frame_all(false); }},

      // ---- Help ----
      {"actionShortcuts", "&Keyboard Shortcuts", {K(Qt::Key_F1)}, "&Help", 0, "This list of keys"},
      {"actionAbout", "&About ZooWorld", {}, "&Help", 0, "Versions of ZooWorld, its pose engine, OpenGL and Qt"},
  };
}
// clang-format on

QString tr_keys(const char* s) { return QCoreApplication::translate(kContext, s); }

}  // namespace

const std::vector<ActionSpec>& action_table() {
  static const std::vector<ActionSpec> table = make_table();
  return table;
}

const ActionSpec* find_action(std::string_view id) {
  for (const ActionSpec& a : action_table())
    if (id == a.id) return &a;
  return nullptr;
}

const ActionSpec* viewport_action_for_key(const QKeySequence& key) {
  for (const ActionSpec& a : action_table())
    if (a.scope == ActionScope::Viewport && std::find(a.keys.begin(), a.keys.end(), key) != a.keys.end()) return &a;
  return nullptr;
}

QString action_text(const ActionSpec& a) { return tr_keys(a.text); }
QString action_help(const ActionSpec& a) { return a.help ? tr_keys(a.help) : QString(); }

const std::vector<KeyBinding>& gesture_bindings() {
  static const std::vector<KeyBinding> table = [] {
    return std::vector<KeyBinding>{
        {tr_keys("Mouse click"), tr_keys("Select a skeleton point (nearest joint within 8 px; empty space clears)"),
         true},
        {tr_keys("Mouse move (left drag)"),
         tr_keys("Camera mode: orbit the camera. Point mode: move the joint under the cursor (it becomes a "
                 "control point). Rotate mode (Shift+R): drag a ring of the gizmo to turn the selected joint"),
         true},
        {tr_keys("Typing a number (Rotate mode)"),
         tr_keys("Rotate the selected joint by that many degrees about the X / Y / Z constraint (none: the view "
                 "axis); '-' flips the sign, Enter applies, Esc cancels"),
         false},
        {tr_keys("Middle drag, Shift+left drag"), tr_keys("Pan the camera"), false},
        {tr_keys("Wheel"), tr_keys("Zoom"), false},
        {tr_keys("Click on the mesh (edit mode, no skeleton)"),
         tr_keys("Place the root joint midway into the volume under the cursor"), false},
        {tr_keys("Ctrl+click on the mesh (edit mode)"),
         tr_keys("Add a child of the selected joint there (with X-mirror: and its twin)"), false},
        {tr_keys("Shift (while dragging a joint)"),
         tr_keys("Edit mode: no snap to volume, the joint stays in the view plane"), false},
        {tr_keys("Drag in the joint tree"),
         tr_keys("Reparent: drop a joint onto its new parent (also Edit ▸ Set Parent…)"), false},
        {tr_keys("Delete (timeline focused)"), tr_keys("Delete the selected keys"), false},
        {tr_keys("Ctrl+C / Ctrl+V (timeline focused)"),
         tr_keys("Copy the selected keys / paste them at the current frame"), false},
        {tr_keys("Timeline mouse"),
         tr_keys("Drag the ruler to scrub; click / Shift+click / box-select keys; drag keys to move them; "
                 "right-click: interpolation"),
         false},
        {tr_keys("Graph editor mouse (timeline ▸ Graph)"),
         tr_keys("Click / Shift+click / box-select keys; drag keys (frame and value; Ctrl: free frames) and handles; "
                 "middle drag pans, wheel zooms frames, Ctrl+wheel values; right-click: handle type, "
                 "interpolation, extrapolation"),
         false},
        {tr_keys("V (graph focused)"),
         tr_keys("Handle type of the selected keys (free, vector, aligned, automatic, "
                 "auto clamped)"),
         false},
        {tr_keys("T (graph focused)"), tr_keys("Interpolation of the selected keys (constant, linear, Bézier)"), false},
        {tr_keys("Shift+E (graph focused)"),
         tr_keys("Extrapolation of the selected keys' tracks (constant, linear, cyclic)"), false},
        {tr_keys("Home (graph focused)"), tr_keys("Frame all: fit the visible curves"), false},
        {tr_keys("A / Alt+A (graph focused)"), tr_keys("Select all keys / none"), false},
        {tr_keys("Delete (graph focused)"), tr_keys("Delete the selected keys"), false},
        {tr_keys("Cancel (status bar)"),
         tr_keys("Stop building the rig (it is built in the background after a skeleton change)"), false},
    };
  }();
  return table;
}

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> rows = [] {
    std::vector<KeyBinding> originals, others;
    std::vector<QString> seen;
    for (const ActionSpec& a : action_table()) {
      if (a.keys.empty() || !a.help) continue;
      QString input;
      if (a.input) {
        input = tr_keys(a.input);
      } else {
        QStringList keys;
        for (const QKeySequence& k : a.keys) keys << k.toString(QKeySequence::PortableText);
        input = keys.join(QStringLiteral(", "));
      }
      if (std::find(seen.begin(), seen.end(), input) != seen.end()) continue;  // one row per shared input
      seen.push_back(input);
      (a.original ? originals : others).push_back({input, action_help(a), a.original});
    }
    std::stable_sort(originals.begin(), originals.end(),
                     [](const KeyBinding& x, const KeyBinding& y) { return x.input < y.input; });
    std::vector<KeyBinding> out;
    for (const KeyBinding& g : gesture_bindings())
      if (g.original) out.push_back(g);
    out.insert(out.end(), originals.begin(), originals.end());
    out.insert(out.end(), others.begin(), others.end());
    for (const KeyBinding& g : gesture_bindings())
      if (!g.original) out.push_back(g);
    return out;
  }();
  return rows;
}

}  // namespace zoo::ui
