#pragma once
// Internal (not installed): which islands (connected components) of a mesh hold a bone, for bone heat's
// loose-part rule (bone_heat.h, rule 2).
#include <vector>

#include "zoo/mesh.h"

namespace zoo::detail {

/// For every component c (comp[i] in 0..ncomp-1 per vertex), whether some bone passes through its inside:
/// a sample of a bone (at 1/4, 1/2 and 3/4 of its length; its point if it has no length) has a generalised
/// winding number |w| >= 1/2 with respect to the component's triangles (Jacobson et al. 2013: robust to
/// holes and to either orientation). Samples outside a component's bounding box are not tested (w is 0 there
/// for a closed surface). Cost O(#samples · #F), OpenMP-parallel over samples.
/// @param[in] bones  per bone: (parent joint, child joint) positions
std::vector<char> islands_holding_bones(const Points& V, const Triangles& F, const std::vector<int>& comp, int ncomp,
                                        const std::vector<std::pair<Vec3, Vec3>>& bones);

}  // namespace zoo::detail
