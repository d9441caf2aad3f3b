#pragma once
// The editor's document (the Tiled pattern, see docs/architecture.md): it owns the data and a QUndoStack; every
// mutation of the data is a QUndoCommand (ui/commands.h) pushed on that stack; each change is announced by one
// typed change event (changed(DocumentChange), document_change.h) that the viewport and the panels observe. Panels
// never call each other: they read the document and call its edit functions.
//
// Two kinds of state live here:
//  - data (undoable, marks the document modified): the skeleton, the handle set and the handle targets
//    (that is, the pose). The rest mesh is the document's identity: a new mesh is a new document.
//  - view state (not undoable, never marks it modified): selection, display settings, mouse mode, axis
//    constraint, the timeline's current frame and its key selection.
//
// Animation: the document owns one AnimationClip (zoo/animation.h; saved in the project's "animation"
// object). Setting the current frame poses the document at that frame: every tracked handle takes the clip's
// value there, untracked handles stay (no undo command, not modified). Posing "exactly" goes through
// RigController::solve_clip_frame (zoo::bake(), the CLI's and the exporters' pose); scrubbing and playback pose
// with the interactive (warm-started) solve and ask for the exact pose when the playhead comes to rest.
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>
#include <string>

#include "zoo/animation.h"
#include "zoo/gait.h"
#include "zoo/mesh.h"
#include "zoo/project.h"
#include "zoo/skeleton.h"
#include "zoo/skeleton_edit.h"
#include "zoo/skeleton_fit.h"
#include "zoo/skeleton_template.h"
#include "zoo/symmetry.h"
#include "zoo/ui/document_change.h"
#include "zoo/ui/pose_targets.h"
#include "zoo/ui/view_settings.h"
#include "zoo/ui/weight_paint_settings.h"

class QUndoStack;

namespace zoo {
class MeshRayCaster;
class WeightBrush;
class Rig;
}  // namespace zoo

namespace zoo::ui {

class RigController;

/// One key of the clip: track index (AnimationClip::tracks) and the key's frame. Key selections are sets of these.
struct KeyRef {
  int track = -1;
  double frame = 0;
  auto operator<=>(const KeyRef&) const = default;
};
using KeySelection = std::set<KeyRef>;

/// The clip of a new document: 24 fps, frames 0..47, no tracks.
AnimationClip default_clip();
/// Hand edits of the pseudo mesh: data, undoable, saved in the project as
/// pseudo_delta / bone_delta / pseudo_offsets (zoo/project.h).
struct PseudoEdits {
  double delta = 0;                          ///< global δ; 0 = auto (default_pseudo_delta)
  std::map<std::string, double> bone_delta;  ///< per-bone δ by bone name (the bone's child joint), > 0
  std::map<int, Vec3> offsets;               ///< pseudo vertex -> offset from build_pseudo_mesh's position
  bool operator==(const PseudoEdits&) const = default;
};

class Document : public QObject {
  Q_OBJECT

 public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  // ---- data --------------------------------------------------------------------------------------------
  bool has_mesh() const { return mesh_.vertex_count() > 0; }
  /// Rest surface: #V by 3 positions, #F by 3 triangles.
  const Mesh& mesh() const { return mesh_; }
  /// File the mesh was read from (empty for a generated mesh).
  const QString& mesh_path() const { return mesh_path_; }
  /// Name shown in the title bar ("bear.off", "untitled").
  QString display_name() const;
  UpAxis up_axis() const { return up_; }

  bool has_skeleton() const { return skeleton_.has_value(); }
  /// Rest skeleton; only valid when has_skeleton().
  const Skeleton& skeleton() const { return *skeleton_; }
  const std::optional<Skeleton>& skeleton_opt() const { return skeleton_; }
  /// Where the skeleton was imported from (empty if none or generated).
  const QString& skeleton_path() const { return skeleton_path_; }
  int joint_count() const { return skeleton_ ? skeleton_->joint_count() : 0; }

  /// Handle joint → target (mesh coordinates). The keys are the handles ("control points"). A joint the clip
  /// tracks but that is not a handle is posed at the clip's value all the same (as bake() does), but is not
  /// in this map: make it a handle (C) to key it.
  const HandleTargets& handle_targets() const { return targets_; }
  bool is_handle(int joint) const { return targets_.count(joint) > 0; }

  /// #J by 3 posed joint positions (the rest positions when nothing is posed); empty without a skeleton.
  const Points& posed_joints() const { return posed_joints_; }
  /// #V by 3 posed surface (the rest surface until the rig deforms it).
  const Points& posed_vertices() const { return posed_vertices_; }
  /// Cost of the last solve (the status bar shows it during a drag).
  const SolveStats& last_pose_stats() const { return last_stats_; }
  /// Why part of the scene is not drawn, or would not export: geometry, a control point's target or a key
  /// beyond the range the view can draw (zoo/ui/view_range.h); empty when all is well. Sent to the status bar
  /// (message) when it changes, and shown over the view.
  const QString& view_warning() const { return view_warning_; }
  /// The rig controller (rig_controller.h): the rig of the document's rest state, its background builds, and
  /// the posing. Installing a rig (RigController::install, a finished build) poses the document again.
  RigController& rig_controller() { return *rig_; }
  const RigController& rig_controller() const { return *rig_; }
  /// Counts every change of the rig or of what it was built for (RigController::generation): caches of rig
  /// data key on it, never on the rig's address (a new rig can be allocated where a freed one was).
  std::uint64_t rig_generation() const;
  /// Counts every change of the rest mesh (a new document, a new mesh): caches of mesh data key on it.
  std::uint64_t mesh_generation() const { return mesh_generation_; }
  /// Starts building the rig in the background with the document's settings (δ, per-bone δ, pseudo-vertex
  /// offsets, influences, skinning, ARAP) and the project's cached weights while they still fit; `force`
  /// (Edit ▸ Rebuild Rig) computes the weights again. Without a mesh or bones: cancels a running build.
  /// No-op when a rig is in use, unless `force`.
  void build_rig(bool force = false);
  /// The opened project's rig in the background: its mesh file read again, its cached weights (bone heat only
  /// if they are stale). False (nothing started) without an opened project with bones.
  bool build_project_rig();
  /// The rig in use takes the document's pseudo-mesh settings (its weights stay: milliseconds), or without a
  /// rig one is built with them (build_rig). A refused pseudo mesh is reported by message().
  void refresh_pseudo_mesh();

  // ---- loading: a new document (clears the undo stack, leaves it unmodified) ---------------------------
  /// Replaces everything with `mesh` (validated first: throws zoo::InvalidInput and changes nothing when it
  /// is unusable). `path` is remembered for the title and the project; may be empty.
  void reset_to_mesh(Mesh mesh, const QString& path, UpAxis up = UpAxis::Y);
  /// Reads a mesh file through the core and resets to it. Throws zoo::Error naming the problem; on a throw
  /// the document is unchanged. `before_replace` (if given) is asked once the file was read and checked,
  /// just before the document is replaced: false leaves it unchanged (and returns false).
  bool open_mesh_file(const QString& path, const std::function<bool()>& before_replace = {});
  /// Empty document.
  void clear();

  // ---- projects (.zoo through zoo/project.h) -----------------------------------------------------------
  /// Opens a project: reads and validates the .zoo file and its mesh, then resets to them (skeleton and
  /// saved handle targets included; nothing to undo, unmodified). Throws zoo::Error naming the file and the
  /// fault; on a throw the document is unchanged. `warnings` receives what the loader tolerated.
  /// The rig is not built here: rig_project() is what to build it from (with the project's settings and
  /// cached weights).
  /// `before_replace` as for open_mesh_file.
  bool open_project_file(const QString& path, std::vector<std::string>* warnings = nullptr,
                         const std::function<bool()>& before_replace = {});
  /// The same for a project in memory (an imported rigged asset: project_from_import) whose mesh `m` was read
  /// from p.mesh_path; `path` is the project file (empty: none yet, Save asks for one). Throws like
  /// open_project_file (the document unchanged); `warnings` in: what the caller found, out: all of them.
  bool open_project_data(Project p, Mesh m, const QString& path, std::vector<std::string>* warnings = nullptr,
                         const std::function<bool()>& before_replace = {});
  /// Saves the document as a project at `path` (atomic; the previous file stays intact on an error) and
  /// marks it unmodified, remembering `path` for Save. `rig`: the rig in use for the current mesh and
  /// skeleton, whose weights and pseudo mesh are cached in the project (nullptr: saved without weights,
  /// computed when opened). Throws zoo::Error (no mesh file, no skeleton, I/O) and changes nothing then.
  void save_project_file(const QString& path, const Rig* rig = nullptr);
  /// Writes the project to `path` without touching the document's state (autosave / recovery).
  void write_project_copy(const QString& path, const Rig* rig = nullptr) const;
  /// The project as it would be saved now (throws InvalidInput when the document cannot be a project).
  Project to_project(const Rig* rig = nullptr) const;
  /// The project file this document was opened from / saved to (empty for none).
  const QString& project_path() const { return project_path_; }
  /// Forgets the project path (a recovered document must be saved under a chosen name).
  void set_project_path(const QString& path);
  /// The project last opened or saved (its settings, cached weights, animation and unknown keys are kept
  /// when saving again); nullopt for a document started from a mesh.
  const std::optional<Project>& base_project() const { return project_; }
  /// Editor view state saved in the project (its top-level "editor" object, camera_state.h): what the
  /// opened project had (null for none), and what to_project() writes: the provider's answer when one is
  /// set (the viewport provides its camera), else what was opened. Not undoable, never marks it modified.
  const nlohmann::json& opened_view() const { return opened_view_; }
  void set_view_provider(std::function<nlohmann::json()> provider) { view_provider_ = std::move(provider); }
  /// What the unsaved changes are, for the unsaved-changes question: "pose", "keys", "skeleton",
  /// "pseudo mesh", "up axis", "recovered work" (each at most once, in that order); empty when unmodified.
  QStringList unsaved_changes() const;
  /// Marks the document modified without an undo step (a recovered autosave is unsaved work): modified
  /// until saved or replaced, with nothing to undo.
  void mark_modified();
  /// The rig the document poses with (always one of the current mesh and skeleton: RigController::fits),
  /// nullptr while there is none.
  const Rig* rig_in_use() const;

  // ---- edits: each pushes exactly one undo command -----------------------------------------------------
  /// Sets (or with nullopt removes) the skeleton; clears the handles and the pose. Throws InvalidInput if a
  /// joint lies far outside the mesh's bounding box (a skeleton for another mesh or unit), changing nothing.
  void set_skeleton(std::optional<Skeleton> skeleton, const QString& source_path = {});
  /// Reads a skeleton file through the core and sets it. Throws zoo::Error; then nothing changes.
  void import_skeleton_file(const QString& path);
  // Skeleton edits by hand: each is one undo step (the handles are cleared with it and come back on undo),
  // and the editor rebuilds the rig in the background after it (a Skeleton change).
  /// E: adds a child joint to `joint`, placed along the parent → joint direction (half the bone's length; a
  /// tenth of the mesh's size from the root), named "<joint>.child" (made unique), and selects it. Returns
  /// the new joint's index, or -1 (nothing pushed) without a valid joint.
  int extrude_joint(int joint);
  /// Delete: removes `joint`; its children go to its parent. The root can be deleted only when it has at
  /// most one child (which becomes the root). Returns false (nothing pushed, message emitted) otherwise.
  bool delete_joint(int joint);
  /// Renames `joint`. Returns false (nothing pushed, message emitted) for an empty or already used name.
  bool rename_joint(int joint, const QString& name);

  /// C: makes `joint` a handle held at its current posed position. Returns false (and pushes nothing) if it
  /// is out of range or already a handle.
  bool add_handle(int joint);
  /// R: frees `joint`. Returns false (pushes nothing) if it is not a handle.
  bool remove_handle(int joint);
  /// Starts a drag; the returned key ties every move of this drag into one undo step.
  int begin_drag();
  /// Moves handle `joint` to `target` during drag `drag_key` (pushes a command that merges into the
  /// previous one of the same drag). Returns false if `joint` is not a handle or `target` is not finite.
  bool drag_handle(int drag_key, int joint, const Vec3& target);
  /// Ends the drag: the next drag is a new undo step.
  void end_drag();
  /// Generic: replaces all handle targets (one undo step, merged with the previous one if `merge_key` != 0
  /// equals its key).
  void change_handle_targets(HandleTargets targets, const QString& text, int merge_key = 0);

  // ==== Posing: rotations, gestures, auto-key, pose tools (document_pose.cpp) ==========================
  /// Rotation handles (data, undoable, saved as the project's "rotations"): joint → absolute rotation (rest →
  /// posed) of the bones starting at the joint, about the joint (zoo/rig.h). Tracked ones follow the clip.
  const RotationTargets& rotations() const { return rotations_; }
  bool has_rotation(int joint) const { return rotations_.count(joint) > 0; }
  /// True if `joint` can be rotated (it has a child bone); otherwise false and *why says so.
  bool can_rotate(int joint, QString* why = nullptr) const;
  /// Where a rotation of `joint` starts from: its rotation handle, else the clip's rotation at this frame,
  /// else the posed rotation of its first child bone (the rig's), else the identity.
  Eigen::Quaterniond current_rotation(int joint) const;
  /// A pose gesture (a point drag, a rotate drag, a typed rotation) is one undo step called `text`: it may
  /// make `joint` a control point first (a drag on a joint that is none, the rotate tool's pivot) and, with
  /// auto-key on, keys what it changed when it ends. Returns the gesture's merge key (begin_drag's).
  int begin_pose_gesture(int joint, const QString& text);
  /// Ends the gesture: `keep` false undoes everything it did (Esc) and leaves no step.
  void end_pose_gesture(bool keep);
  /// Rotates `joint` (absolute rotation, rest → posed) inside gesture `key`; the moves of one gesture merge.
  /// False (message) when the joint cannot rotate or the rotation is not finite.
  bool rotate_joint(int key, int joint, const Eigen::Quaterniond& rotation);
  /// Generic: replaces the rotation handles (one undo step, merged by `merge_key` like change_handle_targets).
  void change_rotations(RotationTargets rotations, const QString& text, int merge_key = 0);
  /// Generic: replaces the handle targets and the rotations together, as one undo step (only what differs).
  void change_pose(HandleTargets targets, RotationTargets rotations, const QString& text);

  /// Auto-key (the timeline's record button, view state): every pose gesture keys the channels it changed
  /// at the current frame.
  bool auto_key() const { return auto_key_; }
  void set_auto_key(bool on);
  /// Tracks whose joint's pose differs from the clip at the current frame (a change not keyed yet): the
  /// timeline draws their rows and the frame number orange. Moving the playhead away poses the clip again;
  /// the unkeyed pose stays recoverable by undo (a step "Leave unkeyed pose" is pushed).
  std::set<int> unkeyed_tracks() const;

  /// Pose ▸ Copy Pose: remembers the selected joint's pose (or every control point's and rotation's).
  int copy_pose(bool selected_only);
  bool has_copied_pose() const { return !pose_clipboard_.empty(); }
  /// Pose ▸ Paste Pose (mirrored: onto the .L ↔ .R twins, reflected across the mesh's symmetry plane). The
  /// joints become control points (and rotation handles) at the copied values. One undo step.
  bool paste_pose(bool mirrored);
  /// Pose ▸ Reset: the selected joint (or all joints) back to rest: its control point at its rest position,
  /// its rotation removed. One undo step.
  bool reset_pose_of(bool selected_only);
  /// Pose ▸ Select Mirror: selects the selected joint's twin.
  bool select_mirror();

  /// One ghost of the onion skin: the frame offset from the current frame (negative: before) and the posed
  /// joints there.
  struct Ghost {
    int offset = 0;
    const Points* joints = nullptr;
  };
  /// The onion skin's ghosts now (display().onion_skin; frames inside the clip's range only; empty without a
  /// rig). The clip is baked (as bake() and the exporters pose it) once per change of the clip, the handles or
  /// the rig — not during a drag, whose ghosts stay as they were — and the ghosts are looked up in it; the
  /// document's pose is not touched.
  std::vector<Ghost> onion_ghosts() const;
  /// Changes whenever the ghosts may have changed (for GPU buffers keyed on it).
  std::uint64_t onion_key() const;

  // ---- view state --------------------------------------------------------------------------------------
  /// Selected joint, -1 for none.
  int selected_joint() const { return selected_; }
  void set_selected_joint(int joint);
  const DisplaySettings& display() const { return display_; }
  void set_display(const DisplaySettings& d);
  void toggle_surface();      // B
  void toggle_transparent();  // T
  void toggle_wireframe();
  void toggle_skeleton();
  void toggle_grid();
  void toggle_heat_map();     // H
  void toggle_pseudo_mesh();  // P
  void toggle_onion_skin();   // O
  /// The bone whose weights the heat map shows: the bone ending at the selected joint, for the root the
  /// bone to its first child; -1 without a selection or skeleton.
  int heat_bone() const;
  MouseMode mouse_mode() const { return mouse_mode_; }
  void set_mouse_mode(MouseMode m);
  void toggle_mouse_mode();  // M
  Axis axis() const { return axis_; }
  void set_axis(Axis a);
  /// X / Y / Z: constrain to `a`; pressing the active axis again returns to the free view-plane drag.
  void toggle_axis(Axis a);

  /// Project data, undoable: the up axis (grid plane, camera orbit axis, exporters' conversion).
  void set_up_axis(UpAxis up);
  /// Project data, undoable: surface refinement (View ▸ Refine Surface; the project's "refine"). On, the posed
  /// surface is the skinned one refined by whole-surface ARAP (surface_refine.h): refine_iterations() per
  /// settled pose, as many as fit in a frame while dragging (RigController), converged when the drag stops.
  bool refine_surface() const { return refine_surface_; }
  int refine_iterations() const { return refine_iterations_; }
  void set_refine_surface(bool on);

  // ---- animation (clip data: undoable; current frame and key selection: view state) ------------------
  const AnimationClip& clip() const { return clip_; }
  /// Index of the track of `joint` (by name), or -1.
  int track_of_joint(int joint) const;
  /// The joint a track animates, or -1 (a pseudo-vertex track, or a joint this skeleton lacks).
  int joint_of_track(int track) const;
  int current_frame() const { return frame_; }
  /// Moves the playhead (clamped to the clip's range) and poses that frame: `exact` through
  /// RigController::solve_clip_frame (as bake() does; the playhead at rest), otherwise the interactive solve
  /// (scrubbing, playback). Not undoable, does not mark the document modified.
  void set_current_frame(int frame, bool exact = true);
  /// Poses the current frame again, exactly (scrub released, playback paused).
  void pose_current_frame_exactly() { pose_frame(true); }
  /// The nearest key frame (any track; the selected handle's track when it has one) after / before the
  /// current frame, or nullopt.
  std::optional<int> adjacent_key_frame(bool next) const;

  /// Sets fps and frame range (one undo step; merged with the previous timing edit of the same non-zero
  /// `merge_key`, from new_merge_key()). False (message, nothing pushed) for fps <= 0 or first > last.
  bool set_clip_timing(double fps, int first_frame, int last_frame, int merge_key = 0);
  /// A merge key no other edit has (drags and key drags draw theirs from the same counter).
  int new_merge_key() { return next_drag_key_++; }
  /// I / Shift+I: keys the selected joint (all control points and rotation handles) at the current frame:
  /// its target and its rotation, creating its track. False (message) when there is no such joint.
  bool insert_key(bool all_handles);
  /// Delete: removes the selected keys (one undo step). Returns how many.
  int delete_selected_keys();
  /// A key drag: begin_key_drag() hands out a merge key; every move_selected_keys of the drag merges into one
  /// undo step; end_key_drag() poses the frame exactly.
  int begin_key_drag();
  void end_key_drag();
  /// Moves the selected keys by `delta` frames (the selection follows). False (message, nothing pushed) when
  /// a key would land on an unselected key of its track.
  bool move_selected_keys(int delta, int merge_key = 0);
  /// Ctrl+C: remembers the selected keys (joint names, frames relative to the earliest one).
  int copy_selected_keys();
  bool has_copied_keys() const { return !clipboard_.empty(); }
  /// Ctrl+V: the copied keys at the current frame (replacing keys there; tracks created), selected. One step.
  bool paste_keys();
  /// Sets the interpolation of the selected keys (one undo step). False when none is selected.
  bool set_selected_keys_interpolation(Interpolation interpolation);
  /// Generic: replaces the clip (one undo step, merged with the previous one if `merge_key` != 0 equals its
  /// key). Throws InvalidInput (nothing pushed) for an invalid clip.
  void change_clip(AnimationClip clip, const QString& text, int merge_key = 0);
  /// Animation ▸ Generate Gait: the gait's keys (zoo/gait.h, from the skeleton's legs) replace the clip, the
  /// control points go (they would pin the body), the playhead goes to the first frame. Undo steps merge by
  /// `merge_key` (the dialog's live preview). False with *error saying why (no legs, options).
  bool apply_gait(const GaitOptions& options, GaitReport* report = nullptr, QString* error = nullptr,
                  int merge_key = 0);

  const KeySelection& selected_keys() const { return key_selection_; }
  void set_selected_keys(KeySelection keys);

  QUndoStack* undo_stack() const { return undo_; }
  bool is_modified() const;

  // ==== Skeleton edit mode and pseudo-mesh editing ========================
  // Edit mode (Tab, view state): dragging a joint moves its REST position (not the pose), with snap to
  // volume; with the pseudo mesh shown, dragging a pseudo vertex stores a hand-edit offset. Each drag is one
  // undo step (the begin_drag / end_drag keys above); the rig is rebuilt once the drag ended.
  bool edit_mode() const { return edit_mode_; }
  void set_edit_mode(bool on);
  void toggle_edit_mode();  // Tab
  /// Snap to volume while moving a joint (the viewport applies it; Shift held during the drag disables it).
  bool snap_to_volume() const { return snap_; }
  void set_snap_to_volume(bool on);

  /// Moves joint `joint`'s rest position to `position` during drag `drag_key` (all moves of one drag merge
  /// into ONE undo step; 0: a step of its own). Like every skeleton edit it clears the handles (back on
  /// undo). Returns false (nothing pushed) for no skeleton, a bad joint or a non-finite position.
  bool move_joint(int drag_key, int joint, const Vec3& position);
  /// True while a move_joint drag runs: the editor waits for skeletonDragFinished before rebuilding the rig.
  bool skeleton_drag_active() const { return current_drag_ != 0 && skeleton_drag_moved_; }
  /// Reparents `joint` under `parent` (one undo step). Refused with a message (returns false, nothing pushed)
  /// for the root (a skeleton has exactly one root), for a parent of -1 (a second root), for a parent that is
  /// the joint itself or one of its descendants (a cycle), and when `parent` already is its parent.
  bool set_joint_parent(int joint, int parent);
  /// Writes the skeleton in the original's text format (skeleton_io.h), atomically. Throws zoo::Error
  /// (no skeleton: InvalidInput; I/O: IoError naming the file); the file is untouched then.
  void export_skeleton_file(const QString& path) const;

  // ==== Skeleton authoring (document_skeleton.cpp; the operations are zoo/skeleton_edit.h) =============
  // Each is one undo step. With X-mirror on, an edit of a joint that has a mirror twin (by ".L" / ".R" name,
  // else by position across the mesh's symmetry plane) does the same to the twin in the same step.
  /// Edit mode, a click on the mesh at `position` (the volume midpoint under the cursor): with no skeleton
  /// it places the root; with a joint selected (Ctrl+click) it adds a child of it there and selects it. A new
  /// joint off the plane of a centre parent is named for its side (".L" / ".R") and, mirrored, gets its twin.
  /// Returns the new joint, or -1 (message emitted, nothing pushed).
  int add_joint_at(const Vec3& position);
  /// Inserts a joint halfway along the bone that ends at `joint`. Returns the new joint or -1 (message).
  int subdivide_bone(int joint);
  /// Removes `joint` and everything below it (and their tracks). False (message) for the root or no joint.
  bool delete_subtree(int joint);
  /// Skeleton ▸ Symmetrize: creates / moves the other side's joints as the mirror image of one side.
  bool symmetrize(MirrorSource source = MirrorSource::Auto);
  /// Skeleton ▸ New from Template: the template fitted to the mesh (up axis, forward_axis()) replaces the
  /// skeleton. False (message) without a mesh or when the fit fails.
  bool new_from_template(SkeletonTemplate t);
  /// Replaces the skeleton by `skeleton` as one undo step called `text` (an automatic skeleton, a template).
  void replace_skeleton(Skeleton skeleton, const QString& text);
  /// Where the animal faces, for templates and side names: a signed axis index 0..5 = +X, -X, +Y, -Y, +Z, -Z.
  /// View state; by default the horizontal axis along which the mesh is longest, positive.
  int forward_axis() const;
  /// The up axis as a unit vector.
  Vec3 up_direction() const { return up_vector(up_); }
  void set_forward_axis(int signed_axis);
  Vec3 forward_direction() const;
  /// X-mirror editing (view state).
  bool x_mirror() const { return x_mirror_; }
  void set_x_mirror(bool on);
  /// The mesh's left/right symmetry plane (containing the up axis), computed on first use for each mesh;
  /// nullptr without a mesh or when it cannot be found.
  const SymmetryPlane* symmetry_plane() const;
  /// The mirror twin of `joint` (itself for a centre joint), or -1.
  int mirror_twin(int joint) const;
  /// A ray caster of the rest mesh (built on first use for each mesh), nullptr without a mesh.
  const MeshRayCaster* rest_caster() const;
  /// The skeleton against the mesh: joints and bones outside it (recomputed after each skeleton change).
  const SkeletonFit& skeleton_fit() const;

  const PseudoEdits& pseudo_edits() const { return pseudo_; }
  /// Global δ (0 = auto). One undo step; false (nothing pushed) when negative / not finite or unchanged.
  bool set_pseudo_delta(double delta);
  /// Per-bone δ of bone `bone` (skeleton.h numbering); nullopt resets it to the global δ. One undo step.
  bool set_bone_delta(int bone, std::optional<double> delta);
  /// Sets the hand-edit offset of pseudo vertex `vertex` during drag `drag_key` (merged into one step).
  bool drag_pseudo_vertex(int drag_key, int vertex, const Vec3& offset);
  /// Removes every pseudo-vertex offset (one undo step; false if there is none).
  bool reset_pseudo_offsets();
  /// Generic: replaces the pseudo edits (one undo step, merged like change_handle_targets).
  void change_pseudo_edits(PseudoEdits edits, const QString& text, int merge_key = 0);
  /// What the rig is built from now: the base project's settings (weights settings, skinning, ARAP, cached
  /// weights if still valid) with the current skeleton and pseudo edits (per-bone δ of joints that are no
  /// bone ends dropped). mesh_path may be empty (a generated mesh). Handles are not included.
  Project rig_project() const;
  /// Raw writer (ChangePseudoEdits and SetSkeleton only). `notify` false: no PseudoEdits change (a skeleton
  /// command changes both and announces it as one Skeleton change).
  void apply_pseudo_edits(const PseudoEdits& edits, bool notify = true);

  // ---- used by the undo commands only (they are the only writers of the data) --------------------------
  void apply_handle_targets(const HandleTargets& targets);
  void apply_rotations(const RotationTargets& rotations);
  /// LeaveUnkeyedPose only: the playhead at `frame` with these handles and rotations; `follow_clip` poses the
  /// tracked joints from the clip (`exact` as set_current_frame), otherwise the pose is solved as given.
  void apply_frame_pose(int frame, const HandleTargets& targets, const RotationTargets& rotations, bool follow_clip,
                        bool exact);
  void apply_skeleton(const std::optional<Skeleton>& skeleton, const QString& source_path, const HandleTargets& targets,
                      const RotationTargets& rotations);
  void apply_up_axis(UpAxis up);
  void apply_refine_surface(bool on);
  void apply_clip(const AnimationClip& clip);

  // ==== Skin weights: weight paint mode and the Weights menu (document_weights.cpp) ====================
  // The weights are data (undoable, saved in the project's sidecar as edited weights, WeightsSource::Imported):
  // the document keeps the edited weights of each skeleton they were made for (a skeleton edit and its undo
  // give them back), and the rig in use skins with them. One stroke or one Weights-menu tool = one undo step.
  /// The weights the rig skins with now (edited ones included); nullptr without a rig for this document.
  const SkinWeights* skin_weights() const;
  /// Counts every change of skin_weights()' contents (caches of weight data key on it and rig_generation).
  std::uint64_t weights_generation() const { return weights_generation_; }
  /// True when the current skeleton's weights were edited (painted, a tool, imported) in this document.
  bool weights_edited() const;
  /// Weight paint mode (Shift+W, view state): the left button paints the heat-mapped bone's weights.
  bool weight_paint_mode() const { return weight_paint_; }
  void set_weight_paint_mode(bool on);
  const WeightPaintSettings& weight_paint_settings() const { return paint_settings_; }
  void set_weight_paint_settings(const WeightPaintSettings& s);
  /// Per-bone locks (view state): a locked bone's weights are never changed by the brush or the tools.
  const BoneLocks& weight_locks() const { return weight_locks_; }
  bool bone_locked(int bone) const;
  void set_bone_locked(int bone, bool locked);
  /// The brush of the current mesh and skeleton (built on first use: grid, one-ring, mirror maps).
  WeightBrush* weight_brush();
  /// Starts a stroke on heat_bone(): false (message) without a rig, a bone, or when the bone is locked.
  bool begin_weight_stroke();
  /// One dab at `rest_centre` (rest-space, on the surface) with the paint settings and a world radius; the
  /// rig re-skins the changed vertices, the views are told. Returns the changed vertices (empty outside a stroke).
  std::vector<int> weight_dab(const Vec3& rest_centre, double radius_world);
  /// Ends the stroke: `keep` pushes one undo step with the changed vertices' weights before / after; false
  /// restores them (Esc).
  void end_weight_stroke(bool keep);
  bool weight_stroke_active() const { return stroke_.has_value(); }
  /// A Weights-menu tool's result as one undo step called `text` (only the rows that differ are kept).
  /// False (nothing pushed) without a rig, or when nothing changed.
  bool apply_weight_tool(const SkinWeights& result, const QString& text);
  /// Replaces all weights (File ▸ Import Weights): one undo step; validated (InvalidInput, nothing pushed).
  void import_weights(SkinWeights weights, const QString& text);
  /// Raw writers (the weight commands only): rows of `vertices` (K columns each), or everything.
  void apply_weight_rows(const std::vector<int>& vertices, const Eigen::MatrixXi& bones,
                         const Eigen::MatrixXd& weights);
  void apply_weights(const SkinWeights& weights);
  /// Adds the edited weights of the current skeleton to `p` (WeightsSource::Imported); nothing without any.
  void add_edited_weights(Project& p) const;

 Q_SIGNALS:
  /// The data changed: what, in `change.parts` (a reset, the mesh, the skeleton, the handle set, the pose, the
  /// clip, the pseudo edits, the up axis, the surface refinement, the weights), once per change.
  void changed(const zoo::ui::DocumentChange& change);
  // ---- view state and file state: signals of their own ----
  void selectionChanged(int joint);
  void displayChanged();
  void mouseModeChanged(zoo::ui::MouseMode mode);
  void axisChanged(zoo::ui::Axis axis);
  void modifiedChanged(bool modified);
  /// The project path changed (title bar, recent files).
  void projectPathChanged(const QString& path);
  /// Text for the status bar ("joint 'head' is not a control point: press C first").
  void message(const QString& text);
  void currentFrameChanged(int frame);
  void keySelectionChanged();
  void autoKeyChanged(bool on);
  // ---- skeleton edit mode / pseudo-mesh editing ----
  void editModeChanged(bool on);
  void snapToVolumeChanged(bool on);
  /// A drag that moved joints ended: the rig can be rebuilt now.
  void skeletonDragFinished();
  // ---- skin weights ----
  void weightPaintModeChanged(bool on);
  void weightPaintSettingsChanged();
  void weightLocksChanged();

 private:
  /// to_project's part for the opened project's handles on non-joint pseudo vertices: appended to p.handles.
  void keep_pseudo_vertex_handles(Project& p) const;
  /// Tracked handles take the clip's values at the current frame; then a solve (see set_current_frame).
  void pose_frame(bool exact);
  /// Tracked handles' targets and rotations := the clip's values at the current frame (no signal).
  void evaluate_tracked_targets();
  /// rotations_ plus the clip's rotations of tracked joints that are not rotation handles.
  RotationTargets posing_rotations() const;
  /// Keys `joint`'s position (a control point) and rotation (a rotation handle) at the current frame into `c`
  /// (creating its track; a re-key keeps the key's interpolation). Returns the track index.
  int key_joint(AnimationClip& c, int joint) const;
  /// Keys what the gesture changed (auto-key), one step inside the gesture.
  void auto_key_joint(int joint);
  /// solve_pose(), or with `exact` RigController::solve_clip_frame at the current frame (no signal).
  void solve_current(bool exact);
  /// The targets the rig poses: the handles plus the joints the clip tracks that are not handles (at the
  /// clip's values at the current frame; bake() poses them too).
  HandleTargets posing_targets() const;
  void reset_animation(std::optional<AnimationClip> clip);
  void push_skeleton_edit(Skeleton skeleton, const QString& text, int select,
                          std::optional<AnimationClip> clip = std::nullopt);
  /// The start of every reset (new mesh, clear, open project): data, view state and clip to defaults, undo
  /// history gone; no signal yet.
  void reset_data(Mesh mesh, const QString& path, UpAxis up);
  /// The end of every reset: rig controller reset, pose solved, unmodified, and every view told (one change with
  /// every part, DocumentChange::kEverything, then selectionChanged).
  void finish_reset();
  /// The rig controller takes the current rest state (mesh, skeleton) and refinement setting; the pose is rest.
  void reset_rig();
  /// A rig was installed or its pseudo mesh replaced: the edited weights go in, and the pose is solved again.
  void on_rig_changed();
  void solve_pose();
  // After a solve: the rest pose for one the view cannot draw, and view_warning_ (document_view_range.cpp).
  void check_view_range();
  QString find_view_fault() const;
  bool pose_out_of_view_range() const;

  QUndoStack* undo_ = nullptr;
  RigController* rig_ = nullptr;  // a child QObject
  std::uint64_t mesh_generation_ = 0;
  bool unsaved_without_steps_ = false;  // mark_modified()
  nlohmann::json opened_view_;
  std::function<nlohmann::json()> view_provider_;
  Mesh mesh_;
  QString mesh_path_;
  QString project_path_;
  std::optional<Project> project_;
  UpAxis up_ = UpAxis::Y;
  bool refine_surface_ = false;
  int refine_iterations_ = Project{}.refine_iterations;
  std::optional<Skeleton> skeleton_;
  QString skeleton_path_;
  HandleTargets targets_;
  RotationTargets rotations_;
  Points posed_joints_;
  Points posed_vertices_;
  SolveStats last_stats_;
  QString view_warning_;
  bool pose_fell_back_ = false;

  int selected_ = -1;
  DisplaySettings display_;
  MouseMode mouse_mode_ = MouseMode::Camera;
  Axis axis_ = Axis::None;
  int next_drag_key_ = 1;
  int current_drag_ = 0;

  AnimationClip clip_ = default_clip();
  int frame_ = 0;
  KeySelection key_selection_;
  int current_key_drag_ = 0;
  bool auto_key_ = false;
  // the pose gesture in progress (begin_pose_gesture)
  int gesture_joint_ = -1;
  bool gesture_open_ = false;
  QString gesture_text_;
  int single_point_hinted_ = -1;  // the single control point whose "pin the feet" hint was shown
  struct CopiedPose {
    std::string joint;
    std::optional<Vec3> position;
    std::optional<Eigen::Quaterniond> rotation;
  };
  std::vector<CopiedPose> pose_clipboard_;
  std::uint64_t pose_data_generation_ = 0;  // bumped by every change of the clip, handles, rotations
  mutable std::uint64_t onion_baked_for_ = ~0ull, onion_baked_rig_ = ~0ull;
  mutable std::vector<Points> onion_frames_;  // clip frames first..last
  struct CopiedKey {
    std::string joint;
    double offset = 0;
    AnimationKey key;
  };
  std::vector<CopiedKey> clipboard_;
  // ---- skeleton edit mode / pseudo-mesh editing ----
  PseudoEdits pseudo_;
  bool edit_mode_ = false;
  bool snap_ = true;
  bool skeleton_drag_moved_ = false;  // the current drag moved joints (rebuild after end_drag)
  // ---- skeleton authoring ----
  bool x_mirror_ = false;
  int forward_axis_ = -1;  // -1: the default (see forward_axis())
  std::uint64_t skeleton_generation_ = 0;
  mutable std::uint64_t symmetry_mesh_ = ~0ull;
  mutable std::optional<SymmetryPlane> symmetry_;
  mutable std::uint64_t caster_mesh_ = ~0ull;
  mutable std::shared_ptr<const MeshRayCaster> caster_;
  mutable std::uint64_t fit_skeleton_ = ~0ull;
  mutable SkeletonFit fit_;
  /// The skeleton with `joint` edited by `edit`, and with X-mirror the twin too (looked up by name after the
  /// first edit); nullopt when `edit` refused (InvalidInput: its message emitted).
  template <class Edit>
  std::optional<Skeleton> edit_with_twin(int joint, Edit edit);
  /// The clip without the tracks of joints that `next` no longer has (nullopt: nothing to drop).
  std::optional<AnimationClip> clip_without_lost_joints(const Skeleton& next) const;
  // ---- skin weights (document_weights.cpp) ----
  /// The rig in use, writable (nullptr without one).
  Rig* writable_rig() const;
  /// The edited weights of the current skeleton, made from the rig's on first use (nullptr: no rig, no edits).
  SkinWeights* edited_weights(bool create);
  /// The rig takes the edited weights of the current skeleton (a rig just installed, an undo).
  void sync_weights_to_rig(const std::vector<int>* vertices);
  void reset_weight_edits();
  struct WeightEdit {
    Skeleton skeleton;
    SkinWeights weights;
  };
  std::vector<WeightEdit> weight_edits_;  // newest last, at most a few skeletons
  std::uint64_t weights_generation_ = 0;
  bool weight_paint_ = false;
  WeightPaintSettings paint_settings_;
  BoneLocks weight_locks_;
  std::unique_ptr<WeightBrush> brush_;
  std::uint64_t brush_mesh_ = ~0ull, brush_skeleton_ = ~0ull;
  struct Stroke {
    SkinWeights before;         // the weights when the stroke began
    std::vector<char> touched;  // per vertex
    std::vector<int> vertices;  // touched, in first-touch order
    int bone = -1;
  };
  std::optional<Stroke> stroke_;
};

}  // namespace zoo::ui
