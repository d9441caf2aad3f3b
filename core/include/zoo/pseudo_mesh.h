#pragma once
// The pseudo mesh: a small closed-box proxy around a skeleton that ARAP deforms interactively
// (the original prototype, report §3.2; Zollhöfer et al., "Pseudo-skeleton based ARAP mesh deformation").
// See docs/pseudo_mesh.md for the construction with a diagram.
//
// Construction (build_pseudo_mesh):
//   - Every joint j has a CENTRE vertex exactly at the joint: vertex j (joint_vertex[j] == j). It is the
//     joint's control point: ARAP handles sit there.
//   - Around joints lie RINGS of 4 vertices at distance δ from the centre (a square of diagonal 2δ), in a
//     plane through the joint. Every ring is closed by a CAP: 4 triangles fanning from the centre vertex, so
//     every ring is tied to its joint's control point and the whole pseudo mesh is one connected piece.
//   - Every bone is a BOX: 8 triangles joining the ring at its parent end to the ring at its child end.
//     Each box with its two caps is a closed, consistently (outward) oriented square prism.
//   - Sharing: at a joint where the chain goes on (its parent bone and its straightest child bone, if the
//     chain bends there by at most 120 degrees; at the root the two children pointing most nearly apart, if
//     at least 60 degrees apart), the two bones SHARE one ring, perpendicular to the averaged direction, so
//     bending spreads smoothly along a chain.
//     Every other bone at that joint (branches: legs and tail leaving the pelvis) gets a ring of its own
//     perpendicular to its direction, joined to the same centre vertex by its cap ("hub"). A ring is not
//     shared when the two bones have different δ (so each box keeps its own cross-section) or when the
//     tilted shared ring would make a short box fold over itself (any side of the box shorter, along the
//     bone, than a quarter of the bone's length).
//   - Ring frames are propagated from the root down the hierarchy by parallel transport (the minimal
//     rotation between successive ring normals), so boxes are not twisted.
// Non-manifold edges are expected (a shared ring's edges belong to its cap and to two boxes); no triangle
// is degenerate or duplicated. Each bone's vertex set (its two rings and both joint centres, 10 vertices)
// spans 3D, so a rigid transform fitted to it (Kabsch) fixes the bone's rotation including twist.
#include <map>
#include <string>
#include <vector>

#include "zoo/mesh.h"
#include "zoo/skeleton.h"

namespace zoo {

struct PseudoMeshOptions {
  /// Box half-diagonal δ (distance of a ring vertex from its joint) for every bone; 0 = default_pseudo_delta.
  double delta = 0;
  /// Per-bone override, bone index -> δ (must be finite and > 0).
  std::map<int, double> bone_delta;
};

struct PseudoMesh {
  Mesh mesh;                                    ///< #V by 3 positions, #F by 3 triangles
  std::vector<int> joint_vertex;                ///< #joints: joint -> its centre (control) vertex
  std::vector<std::vector<int>> vertex_bones;   ///< #V: vertex -> bones it belongs to (ascending)
  std::vector<std::vector<int>> bone_vertices;  ///< #bones: bone -> its vertices (ascending)
  double delta = 0;                             ///< the δ used for bones without an override
};

/// The default δ: a quarter of the mean bone length. Bone length, not the skeleton's overall size, because
/// it is the rig's resolution: a box wider than the bones around it makes shared rings at bends fold over
/// and hides the joints; a quarter keeps boxes clearly longer than wide while staying thick enough for a
/// well-conditioned ARAP. On the original's bear (28 bones, mean 0.198) it gives 0.049, the δ = 0.05 the
/// original used.
/// @param[in] skeleton  with at least one bone
/// @throws InvalidInput if the skeleton has no bone
double default_pseudo_delta(const Skeleton& skeleton);

/// Builds the pseudo mesh of a skeleton (see the top of this file).
/// @param[in] skeleton  at least one bone; no zero-length bone
/// @param[in] options   δ and per-bone δ overrides
/// @return pseudo mesh: #joints centre vertices first (vertex j = joint j), then 4 vertices per ring
/// @throws InvalidInput: no bone, a bone of (nearly) zero length (named), δ not finite or <= 0, an override
///         for a bone index out of range
PseudoMesh build_pseudo_mesh(const Skeleton& skeleton, const PseudoMeshOptions& options = {});

/// Reads the original's pseudo mesh: an OFF file (zoo::read_mesh) and its match file — first line the
/// number of entries, then `jointIndex vertexIndex` lines (joint index = position in `skeleton`, which is the
/// file index for skeleton files numbered 0..n-1). Every joint must be matched exactly once.
/// vertex_bones / bone_vertices are derived (assign_pseudo_mesh_bones): a matched (centre) vertex belongs to
/// every bone at its joint; a ring vertex sits at the joint(s) whose matched vertex shares a triangle with it
/// (its cap), else at the nearest joint; a triangle without a matched vertex (a box side) joins rings at the
/// two joints of one bone and belongs, with its 3 vertices, to that bone (to the bone segment nearest to its
/// centroid if its rings name no single bone), so ring vertices shared by two boxes belong to both bones; a
/// vertex on no such triangle belongs to the nearest bone segment(s) (ties within 2%). A bone whose vertex
/// set does not span 3D then also takes the vertices nearest to its segment until it does. delta is the
/// median distance of the unmatched vertices from their nearest bone.
/// @param[in] off_path    pseudo mesh (.off, or any format read_mesh reads)
/// @param[in] match_path  match file
/// @param[in] skeleton    the skeleton the pseudo mesh was built for
/// @throws IoError, ParseError (match file: "FILE:LINE: ..." for counts, garbage, indices out of range,
///         a joint matched twice or not at all), errors of read_mesh
PseudoMesh read_pseudo_mesh(const std::string& off_path, const std::string& match_path, const Skeleton& skeleton);

/// Reads a match file alone. Returns joint -> vertex for `joint_count` joints.
/// @param[in] path          match file
/// @param[in] joint_count   number of joints of the skeleton
/// @param[in] vertex_count  number of vertices of the pseudo mesh (indices must be below it)
std::vector<int> read_match_file(const std::string& path, int joint_count, int vertex_count);

/// Writes the pseudo mesh (zoo::write_mesh, format by the extension of off_path) and its match file
/// (`#joints`, then `j joint_vertex[j]` per joint), each atomically.
/// @throws InvalidInput (invalid mesh), IoError
void write_pseudo_mesh(const std::string& off_path, const std::string& match_path, const PseudoMesh& pm);

/// Derives vertex_bones / bone_vertices for a mesh and joint -> vertex map (what read_pseudo_mesh does).
/// @param[in,out] pm        mesh and joint_vertex set; vertex_bones, bone_vertices and delta are filled in
/// @param[in]     skeleton  its skeleton
void assign_pseudo_mesh_bones(PseudoMesh& pm, const Skeleton& skeleton);

}  // namespace zoo
