// bone_heat_message: what bone heat's robustness rules did, in words (bone_heat.h).
#include <string>

#include "zoo/bone_heat.h"

namespace zoo {

namespace {

std::string bone_name(const Skeleton& skeleton, int b) {
  if (b < 0 || b >= skeleton.bone_count()) return "bone " + std::to_string(b);
  return "'" + skeleton.joint(skeleton.bone(b).child_joint).name + "'";
}

std::string bone_list(const Skeleton& skeleton, const std::vector<int>& bones, size_t limit = 8) {
  std::string out;
  for (size_t k = 0; k < bones.size() && k < limit; ++k) out += (k ? ", " : "") + bone_name(skeleton, bones[k]);
  if (bones.size() > limit) out += " and " + std::to_string(bones.size() - limit) + " more";
  return out;
}

}  // namespace

std::string bone_heat_message(const BoneHeatStats& st, const Skeleton& skeleton) {
  std::string msg;
  auto add = [&msg](const std::string& s) { msg += (msg.empty() ? "" : "; ") + s; };
  constexpr size_t kListed = 8;
  const auto& isl = st.islands_by_distance;
  if (!isl.empty()) {
    std::string s = std::to_string(isl.size()) + " of " + std::to_string(st.components) +
                    " islands weighted from their nearest bones by distance:";
    for (size_t k = 0; k < isl.size() && k < kListed; ++k) {
      const BoneHeatIsland& i = isl[k];
      s += (k ? ", " : " ") + std::to_string(i.vertices) + (i.vertices == 1 ? " vertex" : " vertices") + " (" +
           (!i.sees_bone ? "sees no bone" : "a loose part, no bone inside") + ") from " +
           bone_list(skeleton, i.nearest_bones);
    }
    if (isl.size() > kListed) s += " and " + std::to_string(isl.size() - kListed) + " more";
    add(s);
  }
  if (!st.bones_seen_by_none.empty())
    add("bones no vertex sees (hidden by internal faces?) weighted from their nearest vertices by distance: " +
        bone_list(skeleton, st.bones_seen_by_none));
  if (!st.unweighted_bones.empty())
    add("bones left without weight (every vertex is nearer to other bones, or their weight is below the "
        "minimum / outside the top K): " +
        bone_list(skeleton, st.unweighted_bones));
  if (st.clamped_laplacian) add("the Laplacian was rebuilt with clamped cotangents (degenerate triangles)");
  if (st.fallback_vertices > 0)
    add(std::to_string(st.fallback_vertices) + " vertices given wholly to their nearest bone (no heat reached them)");
  if (!msg.empty()) msg = "bone heat: " + msg;
  return msg;
}

}  // namespace zoo
