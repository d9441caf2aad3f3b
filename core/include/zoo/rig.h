#pragma once
// The rig: surface mesh + skeleton + pseudo mesh + skin weights + handles, and posing.
//
// One pose, as in the original (report §6, Figure 3), only robust and fast:
//   handle targets ──► ARAP on the pseudo mesh (prefactored, warm-started from the previous pose)
//                  ──► one rigid transform per bone, Kabsch-fitted to the bone's pseudo-mesh vertices
//                      (rest → posed; twist included)
//                  ──► posed joints (the joints' centre vertices) and the surface by skinning (LBS or DQS)
//
// Handles are pseudo-mesh vertices (usually joint centres, any pseudo vertex may be one). Changing the
// handle set refactors the pseudo-mesh Laplacian and nothing else; weights are computed once per rig
// (bone heat, the slow part) and only again when the surface or the skeleton changes.
//
// Rotation handles (orientation handles): rotating joint J turns J's subtree about J. The bones starting at J
// (J -> each child) have their pseudo-mesh boxes constrained to the rotated rest boxes,
//   p_v = pivot + R · (rest_v − J_rest),
// so the rest of the body follows by ARAP as it does for position handles. R is absolute (rest → posed, mesh
// coordinates). The pivot is J's position target when J is also a position handle (the CLI and the editor's
// rotate tool make it one), else J's place in an ancestor's rotated box when one holds J (rotations chain down
// the hierarchy, parents first), else where the bone ending at J put J in the current pose (the warm start; the
// root's current position). A box vertex that is a position handle keeps its position target; a vertex in two
// rotated boxes takes the one of the joint nearer the root. Changing the rotation-handle set refactors the
// pseudo-mesh ARAP (like set_handles); changing rotations does not.
//
// Pins: a handle whose target is its rest position is fixed. When it is a leaf joint's (a foot, a hand), or
// both ends of a bone are fixed, that bone is pinned: all its pseudo-mesh vertices are held at rest in the
// ARAP, its transform is exactly the identity, and the surface it dominates stays at rest whatever the
// neighbouring bones' weights (hold_pinned_bones in surface_refine.h), with and without refinement.
//
// Bone frames for exporters: bone b's frame at rest is the identity rotation at its head (parent joint);
// posed it is bone_transforms()[b] · rest frame. ExportScene takes exactly these (export_scene.h).
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "zoo/arap_solver.h"
#include "zoo/bone_heat.h"
#include "zoo/export_scene.h"
#include "zoo/mesh.h"
#include "zoo/progress.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/skeleton.h"
#include "zoo/skin_weights.h"
#include "zoo/skinning.h"

namespace zoo {

struct RigOptions {
  PseudoMeshOptions pseudo;  ///< δ and per-bone δ
  BoneHeatOptions weights;   ///< influences per vertex (K), ...
  SkinningMethod skinning = SkinningMethod::Linear;
  ArapOptions arap = arap_options_fit_first();  ///< energy and weight policy of the pseudo-mesh ARAP
  int iterations = 10;                          ///< ARAP iterations per pose (interactive default; warm-started)
  /// Surface refinement (surface_refine.h): whole-surface ARAP iterations after skinning, the vertices
  /// that one bone dominates held at their skinned positions; 0: off (skinning only).
  int refine_iterations = 0;
  /// A vertex is dominated by a bone whose weight is at least this: refinement holds it, a pin keeps it.
  double dominant_weight = 0.95;
  /// Pins (above): a bone whose end joints are fixed at rest is held exactly, with the surface it dominates.
  /// Off by default until it keeps the neighbouring bones' lengths as well as the plain solve does.
  bool pin_fixed_bones = false;
};

/// Timings of one pose() call, in milliseconds.
struct PoseStats {
  double arap_ms = 0, fit_ms = 0, skin_ms = 0, total_ms = 0;
  int iterations = 0;
  double energy = 0;  ///< pseudo-mesh ARAP energy after the solve
};

class Rig {
 public:
  Rig();
  ~Rig();
  Rig(Rig&&) noexcept;
  Rig& operator=(Rig&&) noexcept;

  /// Builds a rig from scratch: pseudo mesh, bone-heat weights (progress reported, cancellable), skinner.
  /// @param[in] surface   the animal (validated)
  /// @param[in] skeleton  its skeleton (at least one bone), in the surface's coordinates
  /// Throws InvalidInput / Cancelled.
  static Rig build(Mesh surface, Skeleton skeleton, const RigOptions& options = {},
                   const ProgressCallback& progress = {});

  /// Assembles a rig from parts already computed (a loaded project): no weights are computed.
  /// Throws InvalidInput if the parts do not fit together (sizes, bone counts, invalid weights).
  static Rig assemble(Mesh surface, Skeleton skeleton, PseudoMesh pseudo, SkinWeights weights,
                      const RigOptions& options = {});

  // --- parts -------------------------------------------------------------------------------------------
  const Mesh& surface() const;
  const Skeleton& skeleton() const;
  const PseudoMesh& pseudo_mesh() const;
  const SkinWeights& weights() const;
  const RigOptions& options() const;
  /// Replaces the weights (e.g. imported attachment.out). Validated against the surface and the bones.
  void set_weights(SkinWeights weights);
  /// Takes the new weights of `vertices` only (a weight-brush dab, weight_brush.h: O(#vertices)) and re-skins
  /// just those vertices in the current pose; the other vertices' weights must equal the rig's. `weights` is
  /// #V by any K ≤ kMaxInfluences (the rig's K grows if needed). With refinement or pins on, the whole surface
  /// is skinned again on the next access (they couple vertices). Throws InvalidInput (rig unchanged) for
  /// weights of another size or an invalid row among `vertices`.
  void update_weights(const SkinWeights& weights, const std::vector<int>& vertices);
  /// Replaces the pseudo mesh by another one of the same skeleton (a new δ, per-bone δ or hand-moved
  /// vertices: the editor's live pseudo-mesh edits), keeping the surface, the weights and the skinner;
  /// `options` (what it was built with) become options().pseudo. The handles are cleared and the pose is
  /// reset to rest. Throws InvalidInput (rig unchanged) if the pseudo mesh does not belong to the skeleton,
  /// a bone has no vertex or a position is not finite.
  void set_pseudo_mesh(PseudoMesh pseudo, const PseudoMeshOptions& options);
  void set_skinning(SkinningMethod method);
  void set_iterations(int iterations);
  /// Surface refinement iterations per pose (0: off). The refiner (a whole-surface factorisation) is built on
  /// first use. Throws InvalidInput on a negative count.
  void set_refine_iterations(int iterations);
  /// Turns pins (RigOptions::pin_fixed_bones) on or off; the next pose uses the new setting.
  void set_pin_fixed_bones(bool on);
  /// Bones pinned by the last pose (see above), by bone index.
  const std::vector<char>& pinned_bones() const;

  // --- handles -----------------------------------------------------------------------------------------
  /// Pseudo-mesh vertex indices that are handles, in target order.
  const std::vector<int>& handles() const;
  /// Replaces the handle set (distinct pseudo-mesh vertices). Refactors the pseudo-mesh ARAP only.
  /// The current pose is kept: handles keep their current posed position as target.
  void set_handles(std::vector<int> pseudo_vertices);
  /// The handle index of joint j's centre vertex, or -1.
  int handle_of_joint(int joint) const;
  /// Current target of every handle (#handles by 3): where pose() last put them (rest initially).
  Points handle_positions() const;
  /// Joints with a rotation handle (above), in rotation order.
  const std::vector<int>& rotation_handles() const;
  /// Replaces the rotation-handle set (distinct joint indices, each with at least one child bone). Refactors
  /// the pseudo-mesh ARAP only. Each handle's rotation starts as the current rotation of J's first child bone
  /// (so the current pose is kept). Throws InvalidInput (rig unchanged) naming the joint.
  void set_rotation_handles(std::vector<int> joints);
  /// The rotation-handle index of joint j, or -1.
  int rotation_handle_of_joint(int joint) const;
  /// Current rotation (rest → posed, unit) of every rotation handle, in rotation_handles() order.
  const std::vector<Eigen::Quaterniond>& handle_rotations() const;

  // --- posing ------------------------------------------------------------------------------------------
  /// Poses the rig: ARAP on the pseudo mesh (warm start from the current pose), bone fit, skinning.
  /// @param[in] targets     #handles by 3 target positions, in handles() order
  /// @param[in] iterations  ARAP iterations (-1: options().iterations)
  /// With no handle, the pose is the rest pose. Throws InvalidInput on a wrong size or a non-finite target
  /// (the pose is then unchanged).
  PoseStats pose(const Points& targets, int iterations = -1);
  /// Poses with position targets and rotation targets (#rotation_handles() unit quaternions, rest → posed;
  /// they are normalised). pose(targets) alone keeps the last rotations. Throws InvalidInput on a wrong count
  /// or a non-finite or zero quaternion (the pose is then unchanged).
  PoseStats pose(const Points& targets, const std::vector<Eigen::Quaterniond>& rotations, int iterations = -1);
  /// pose_bones() with rotation targets (as pose() above).
  PoseStats pose_bones(const Points& targets, const std::vector<Eigen::Quaterniond>& rotations, int iterations = -1);
  /// Like pose() but stops after the bone fit: the surface is not skinned now (PoseStats::skin_ms is 0).
  /// bone_transforms(), posed_pseudo() and posed_joints() are current; posed_surface() / posed_normals() skin
  /// on their first call afterwards, so every accessor still returns what pose() would have given. For
  /// baking, which needs only the bone transforms of every frame (skinning a 50k surface is most of a
  /// pose's time). Throws as pose().
  PoseStats pose_bones(const Points& targets, int iterations = -1);
  /// Back to the rest pose (and ARAP's warm start forgotten).
  void reset_pose();
  /// Poses the bones directly (no ARAP solve): bone_transforms() become `transforms` (#bones, rest → posed),
  /// the joints and the pseudo mesh follow them (a joint where the bone ending at it puts it, the root where its
  /// first bone puts it; a pseudo vertex moved by its first bone), the surface is skinned lazily and ARAP's warm
  /// start is forgotten. A clip's rigid bone motion (animation_bake.h). Throws
  /// InvalidInput (pose unchanged) on a wrong count or a non-finite transform.
  void set_bone_pose(const std::vector<Eigen::Isometry3d>& transforms);

  /// Everything the next warm-started pose_bones() starts from: the pseudo mesh's posed positions and ARAP's
  /// rotations. Restoring a saved state (set_pose_state) and posing on gives the same bits as posing on from
  /// where it was saved, with the same handles: bake() repeats the frames of a held pose without solving them.
  struct PoseState {
    Points pseudo;
    std::vector<Eigen::Matrix3d> rotations;
    std::vector<Eigen::Quaterniond> quaternions;
    /// Bit for bit the same state.
    bool same_bits(const PoseState& other) const;
    /// A 64-bit hash of the bits (equal states, equal hashes).
    std::uint64_t hash() const;
  };
  PoseState pose_state() const;
  /// Restores a state from pose_state() of this rig (with its current handles): the bones are fitted to it;
  /// the surface is skinned lazily. InvalidInput if the sizes do not fit.
  void set_pose_state(const PoseState& state);
  /// Translates the current pose by t (pseudo mesh, joints, bone transforms; the surface is skinned again
  /// lazily). ARAP's energy is translation-invariant, so the next pose() continues exactly as if every earlier
  /// target had been t further: how a looping clip with root motion wraps from its last frame to its first.
  void translate_pose(const Vec3& t);

  const Points& posed_pseudo() const;  ///< #pseudo V by 3
  const Points& posed_joints() const;  ///< #joints by 3 (the joints' centre vertices)
  /// #V by 3. After pose_bones() / reset_pose() the surface is skinned lazily on the first call (so the
  /// first call after one of them is not thread-safe against other calls on the same rig).
  const Points& posed_surface() const;
  const Points& posed_normals() const;  ///< #V by 3 unit normals (skinned lazily like posed_surface())
  /// One rigid transform per bone, rest → posed.
  const std::vector<Eigen::Isometry3d>& bone_transforms() const;

  /// Bone b's frame at rest (identity rotation at its head joint) — the bind pose of exporters.
  Eigen::Isometry3d bone_rest_frame(int bone) const;
  /// The bone whose frame parents bone b's frame in an exported hierarchy: the bone ending at b's head
  /// joint, or -1 when b starts at the root.
  int bone_parent(int bone) const;

  /// Skinned vertices for arbitrary bone transforms (no state change), pins held (bones at the identity).
  Points skin(const std::vector<Eigen::Isometry3d>& bone_transforms) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  void init();         // everything from the surface, weights and pseudo mesh
  void init_pseudo();  // the pseudo-mesh part: bone rest points, parents, ARAP (rebuilt lazily), rest pose
  PoseStats pose_impl(const Points& targets, const std::vector<Eigen::Quaterniond>* rotations, int iterations,
                      bool skin_surface);
  void rebuild_solver();  // the ARAP's constrained set after a change of handles or rotation handles
};

/// True if `rig` was built for exactly this surface (positions bit for bit, triangles) and skeleton
/// (Skeleton::operator==): the one "does this rig still fit" check of the CLI and the editor.
bool rig_fits(const Rig& rig, const Mesh& surface, const Skeleton& skeleton);

/// The ExportScene of a rig with the given per-frame bone transforms (rest → posed, one vector per frame):
/// bones named after their child joints, bind frames, global frames per frame, baked vertices (skinned
/// exactly as the rig skins). The rig's up axis and unit are given by the caller (project settings).
/// `baked_vertices`: false leaves ExportScene::baked_vertices empty (glTF and FBX do not use them; skinning
/// every frame of a big mesh costs more than writing the file); mesh sequences want them (the rig's own
/// skinning, DQS included).
/// `refine_iterations` > 0: the baked vertices are refined (surface_refine.h), frame after frame warm-started
/// from the previous one, with that many iterations each; glTF / FBX skinning is not affected.
ExportScene make_export_scene(const Rig& rig, const std::vector<std::vector<Eigen::Isometry3d>>& frames, double fps,
                              int first_frame, UpAxis up, double metres_per_unit, const std::string& name,
                              bool baked_vertices = true, int refine_iterations = 0);

}  // namespace zoo
