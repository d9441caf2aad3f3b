#pragma once
// Skeleton templates: a quadruped (with or without tail), a biped, a bird and a snake/tail chain, scaled and
// placed to a mesh's extent along given up and forward axes, every joint then snapped inside the mesh near
// the middle of its limb's cross-section (volume_snap.h). Names follow examples/zoo/skeletons.md: root
// `pelvis`, spine `spine.001`..., `chest`, `neck`, `head`; hind legs `pelvis.L` (hip) → `thigh.L` (knee) →
// `shin.L` (ankle) → `foot.L` (→ `toe.L`); front legs / arms / wings `shoulder.L` → `upperarm.L` (elbow) →
// `forearm.L` (wrist) → `hand.L` (→ `finger.L`); `.L` is the animal's own left, up × forward.
//
// Each template is a table of joints in body coordinates: forward f in [-0.5, 0.5] (0 = the middle of the
// mesh's extent along forward, +0.5 its front end), up u in [0, 1] (0 = the lowest point), left l in
// [-0.5, 0.5] (0 = the middle of the width); multiplied by the mesh's extents along the three axes. The
// quadruped's proportions are those of a standing cow (hips and shoulders at 57% of the height, knees and
// elbows at 37%, hocks and wrists at 21%); the biped's a standing human with arms hanging at 45°; the bird's
// a standing bird with folded wings. The chain has `chain_joints` joints evenly along forward, tail end first.
// The template is a starting point for editing by hand (and the automatic skeleton's fallback).
#include <optional>
#include <string>
#include <string_view>

#include "zoo/mesh.h"
#include "zoo/mesh_raycast.h"
#include "zoo/skeleton.h"

namespace zoo {

enum class SkeletonTemplate { Quadruped, QuadrupedNoTail, Biped, Bird, Chain };

/// "quadruped", "quadruped-no-tail", "biped", "bird", "chain".
const char* skeleton_template_name(SkeletonTemplate t);
/// The template of a name (as skeleton_template_name writes it; "snake" and "tail" also mean chain), or nullopt.
std::optional<SkeletonTemplate> parse_skeleton_template(std::string_view name);

struct TemplateFitOptions {
  Vec3 up = Vec3::UnitY();       ///< the mesh's up direction (any non-zero vector)
  Vec3 forward = Vec3::UnitX();  ///< where the animal faces; made perpendicular to up
  int chain_joints = 8;          ///< joints of the chain template (2..64)
  bool snap = true;              ///< snap every joint inside the mesh (else: the scaled table as is)
};

/// The template scaled to `mesh` and snapped inside. `caster` may be given to reuse a ray caster of the same
/// mesh. Throws InvalidInput (invalid mesh, up parallel to forward, zero vectors, chain_joints out of range).
Skeleton fit_skeleton_template(const Mesh& mesh, SkeletonTemplate t, const TemplateFitOptions& options = {},
                               const MeshRayCaster* caster = nullptr);

}  // namespace zoo
