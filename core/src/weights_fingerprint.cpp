// What a set of skin weights was computed for: the fingerprint hashes, whether a project's cached weights
// still fit its mesh, and storing weights in a project with their fingerprint.
#include <string>

#include "fnv_hash.h"
#include "project_json.h"
#include "zoo/error.h"
#include "zoo/project.h"

namespace zoo {

using detail::Fnv;

std::uint64_t mesh_fingerprint_hash(const Mesh& m) {
  Fnv f;
  f.str("mesh");
  f.i64(m.V.rows());
  f.i64(m.F.rows());
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    for (int c = 0; c < 3; ++c) f.f64(m.V(i, c));
  for (Eigen::Index i = 0; i < m.F.rows(); ++i)
    for (int c = 0; c < 3; ++c) f.i64(m.F(i, c));
  return f.h;
}

std::uint64_t skeleton_fingerprint_hash(const Skeleton& s) {
  Fnv f;
  f.str("skeleton");
  f.i64(s.joint_count());
  for (const Joint& j : s.joints()) {
    f.str(j.name);
    f.i64(j.parent);
    for (int c = 0; c < 3; ++c) f.f64(j.position[c]);
  }
  return f.h;
}

std::uint64_t weights_settings_hash(WeightsSource source, const BoneHeatOptions& o) {
  Fnv f;
  f.str(detail::weights_source_name(source));
  f.i64(o.influences);
  if (source == WeightsSource::BoneHeat) {
    f.f64(o.min_weight);
    f.f64(o.heat_constant);
    f.i64(o.visibility ? 1 : 0);
  }
  return f.h;
}

WeightsFingerprint weights_fingerprint(const Mesh& surface, const Skeleton& skeleton, WeightsSource source,
                                       const BoneHeatOptions& options) {
  WeightsFingerprint fp;
  fp.vertex_count = surface.vertex_count();
  fp.bone_count = skeleton.bone_count();
  fp.mesh_hash = mesh_fingerprint_hash(surface);
  fp.skeleton_hash = skeleton_fingerprint_hash(skeleton);
  fp.settings_hash = weights_settings_hash(source, options);
  return fp;
}

std::string stale_weights_reason(const Project& p, const Mesh& surface) {
  if (!p.weights) return "no weights are cached";
  const WeightsFingerprint& fp = p.weights->fingerprint;
  if (fp.vertex_count != surface.vertex_count())
    return "the cached weights are for " + std::to_string(fp.vertex_count) + " vertices, the mesh has " +
           std::to_string(surface.vertex_count());
  if (fp.bone_count != p.skeleton.bone_count())
    return "the cached weights are for " + std::to_string(fp.bone_count) + " bones, the skeleton has " +
           std::to_string(p.skeleton.bone_count());
  if (fp.mesh_hash != mesh_fingerprint_hash(surface))
    return "the mesh " + p.mesh_path + " changed since the weights were computed";
  if (fp.skeleton_hash != skeleton_fingerprint_hash(p.skeleton))
    return "the skeleton changed since the weights were computed";
  if (fp.settings_hash != weights_settings_hash(p.weights_source, p.bone_heat))
    return "the weight settings (source, influences, bone-heat options) changed since the weights were computed";
  if (p.weights->weights.influences != p.bone_heat.influences)
    return "the cached weights have " + std::to_string(p.weights->weights.influences) +
           " influences per vertex, the project asks for " + std::to_string(p.bone_heat.influences);
  return "";
}

void set_project_weights(Project& p, SkinWeights weights, WeightsSource source, const Mesh& surface) {
  validate_skin_weights(weights, surface.vertex_count(), p.skeleton.bone_count(), "project weights");
  p.weights_source = source;
  p.bone_heat.influences = weights.influences;
  CachedWeights cw;
  cw.fingerprint = weights_fingerprint(surface, p.skeleton, source, p.bone_heat);
  cw.weights = std::move(weights);
  p.weights = std::move(cw);
}
}  // namespace zoo
