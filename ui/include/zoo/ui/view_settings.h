#pragma once
// The editor's view settings: what the mouse does, the drag's axis constraint and how the scene is drawn.
// View state (not undoable, never marks the document modified); the document holds them today
// (docs/architecture.md: an EditorState apart from the document is the next step).
#include <QString>

namespace zoo::ui {

/// What the left mouse button does (the original's M key toggles camera / point; Shift+R: rotate).
enum class MouseMode { Camera, Point, Rotate };

/// Constraint of a point drag (the original's X / Y / Z keys; None = free drag in the view plane).
enum class Axis { None, X, Y, Z };

/// How the scene is drawn (B, T and the View menu). View state: not undoable, not saved with a project.
struct DisplaySettings {
  bool show_surface = true;               ///< B: surface mesh shown (false: skeleton-only view)
  bool transparent = false;               ///< T: surface drawn see-through
  bool wireframe = false;                 ///< W: triangle edges drawn over the surface
  bool show_skeleton = true;              ///< K: bones and joints
  bool show_grid = true;                  ///< G: ground grid
  bool skeleton_in_front = true;          ///< parts of the skeleton hidden by the surface are drawn faded on top
  bool heat_map = false;                  ///< H: surface coloured by the selected bone's skin weights (needs the rig)
  bool show_pseudo_mesh = false;          ///< P: wireframe of the rig's posed pseudo mesh (needs the rig)
  bool onion_skin = false;                ///< O: ghosts of the skeleton at frames before / after (needs the rig)
  int onion_before = 2, onion_after = 2;  ///< ghosts before / after the current frame
  int onion_step = 2;                     ///< frames between ghosts
  bool operator==(const DisplaySettings&) const = default;
};

QString to_string(MouseMode m);
QString to_string(Axis a);

}  // namespace zoo::ui
