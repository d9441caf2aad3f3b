// The bridge between a project and a rig: rig options and the pseudo mesh from a project, the rig of a
// project (weights from the cache or recomputed, saved pose restored), and a project from a rig.
#include <chrono>
#include <filesystem>

#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/util.h"

namespace zoo {

namespace fs = std::filesystem;

namespace {}  // namespace

RigOptions rig_options_from_project(const Project& p) {
  RigOptions o;
  o.pseudo.delta = p.pseudo_delta;
  for (const auto& [name, d] : p.bone_delta) {
    const int j = p.skeleton.find(name);
    if (j < 0) throw InvalidInput("project: per-bone delta for an unknown joint '" + name + "'");
    const int b = p.skeleton.bone_of_joint(j);
    if (b < 0) throw InvalidInput("project: per-bone delta for the root joint '" + name + "' (no bone ends there)");
    o.pseudo.bone_delta[b] = d;
  }
  o.weights = p.bone_heat;
  o.skinning = p.skinning;
  o.iterations = p.iterations;
  o.arap.energy = p.arap_energy;
  if (p.refine_surface) {
    if (p.refine_iterations < 1) throw InvalidInput("project: refinement is on with fewer than 1 iteration");
    o.refine_iterations = p.refine_iterations;
  }
  return o;
}

PseudoMesh pseudo_mesh_from_project(const Project& p) {
  PseudoMesh pm = build_pseudo_mesh(p.skeleton, rig_options_from_project(p).pseudo);
  const int n = pm.mesh.vertex_count();
  for (const auto& [v, d] : p.pseudo_offsets) {
    if (v < 0 || v >= n)
      throw InvalidInput("project: hand edit of pseudo-mesh vertex " + std::to_string(v) +
                         ", but the pseudo mesh has " + std::to_string(n) + " vertices");
    if (!d.allFinite())
      throw InvalidInput("project: hand edit of pseudo-mesh vertex " + std::to_string(v) + " is not finite");
    pm.mesh.V.row(v) += d.transpose();
  }
  return pm;
}

Rig rig_from_project(const Project& p, const ProgressCallback& progress, const RigFromProjectOptions& options,
                     RigFromProjectReport* report) {
  const auto t = std::chrono::steady_clock::now();
  Mesh surface = read_mesh(p.mesh_path);
  const double read_ms = ms_since(t);
  Rig rig = rig_from_project(p, std::move(surface), progress, options, report);
  if (report) report->read_ms = read_ms;
  return rig;
}

Rig rig_from_project(const Project& p, Mesh surface, const ProgressCallback& progress,
                     const RigFromProjectOptions& options, RigFromProjectReport* report) {
  RigFromProjectReport local;
  RigFromProjectReport& rep = report ? *report : local;
  rep = RigFromProjectReport{};
  auto t = std::chrono::steady_clock::now();
  const RigOptions ro = rig_options_from_project(p);
  PseudoMesh pm = pseudo_mesh_from_project(p);
  rep.pseudo_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  SkinWeights w;
  const std::string stale = stale_weights_reason(p, surface);
  if (stale.empty()) {
    w = p.weights->weights;
  } else {
    rep.stale_reason = stale;
    if (!options.recompute_stale_weights)
      throw InvalidInput("project weights cannot be used: " + stale +
                         " (recompute them, e.g. with `zooworld-cli rig`)");
    w = compute_bone_heat_weights(surface, p.skeleton, p.bone_heat, progress, &rep.bone_heat);
    rep.weights_recomputed = true;
  }
  rep.weights_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  Rig rig = Rig::assemble(std::move(surface), p.skeleton, std::move(pm), std::move(w), ro);
  std::vector<int> hv;
  bool any_target = false;
  for (const ProjectHandle& h : p.handles) {
    if (!h.joint.empty()) {
      const int j = p.skeleton.find(h.joint);
      if (j < 0) throw InvalidInput("project: handle joint '" + h.joint + "' is not in the skeleton");
      hv.push_back(rig.pseudo_mesh().joint_vertex[j]);
    } else {
      hv.push_back(h.pseudo_vertex);
    }
    any_target = any_target || h.target.has_value();
  }
  rig.set_handles(hv);
  std::vector<int> rj;
  std::vector<Eigen::Quaterniond> rq;
  for (const ProjectRotation& r : p.rotations) {
    const int j = p.skeleton.find(r.joint);
    if (j < 0) throw InvalidInput("project: rotated joint '" + r.joint + "' is not in the skeleton");
    rj.push_back(j);
    rq.emplace_back(r.rotation.w(), r.rotation.x(), r.rotation.y(), r.rotation.z());
  }
  rig.set_rotation_handles(rj);
  rep.assemble_ms = ms_since(t);
  if (any_target || !rj.empty()) {
    t = std::chrono::steady_clock::now();
    Points targets = rig.handle_positions();
    for (size_t k = 0; k < p.handles.size(); ++k)
      if (p.handles[k].target) targets.row(static_cast<Eigen::Index>(k)) = p.handles[k].target->transpose();
    rig.pose(targets, rq, options.restore_iterations);
    rep.pose_ms = ms_since(t);
  }
  return rig;
}

void update_project_from_rig(Project& p, const Rig& rig) {
  const Skeleton& sk = rig.skeleton();
  const RigOptions& ro = rig.options();
  const PseudoMesh& pm = rig.pseudo_mesh();
  const PseudoMesh built = build_pseudo_mesh(sk, ro.pseudo);
  if (built.mesh.V.rows() != pm.mesh.V.rows() || built.mesh.F.rows() != pm.mesh.F.rows() || built.mesh.F != pm.mesh.F)
    throw InvalidInput("project: the rig's pseudo mesh was not built from its skeleton (" +
                       std::to_string(pm.mesh.vertex_count()) + " vertices; build_pseudo_mesh gives " +
                       std::to_string(built.mesh.vertex_count()) + "); a project stores only built pseudo meshes");
  p.skeleton = sk;
  p.pseudo_delta = ro.pseudo.delta;
  p.bone_delta.clear();
  for (const auto& [b, d] : ro.pseudo.bone_delta) p.bone_delta[sk.joint(sk.bone(b).child_joint).name] = d;
  p.pseudo_offsets.clear();
  for (Eigen::Index v = 0; v < pm.mesh.V.rows(); ++v) {
    const Vec3 d = (pm.mesh.V.row(v) - built.mesh.V.row(v)).transpose();
    if (d != Vec3::Zero()) p.pseudo_offsets[static_cast<int>(v)] = d;
  }
  p.bone_heat = ro.weights;
  p.bone_heat.influences = rig.weights().influences;
  p.skinning = ro.skinning;
  p.iterations = ro.iterations;
  p.arap_energy = ro.arap.energy;
  p.refine_surface = ro.refine_iterations > 0;
  if (ro.refine_iterations > 0) p.refine_iterations = ro.refine_iterations;
  CachedWeights cw;
  cw.weights = rig.weights();
  cw.fingerprint = weights_fingerprint(rig.surface(), sk, p.weights_source, p.bone_heat);
  p.weights = std::move(cw);
  p.handles.clear();
  const Points targets = rig.handle_positions();
  const std::vector<int>& hv = rig.handles();
  for (size_t k = 0; k < hv.size(); ++k) {
    ProjectHandle h;
    const int v = hv[k];
    int joint = -1;
    for (int j = 0; j < sk.joint_count(); ++j)
      if (pm.joint_vertex[j] == v) joint = j;
    if (joint >= 0)
      h.joint = sk.joint(joint).name;
    else
      h.pseudo_vertex = v;
    const Vec3 target = targets.row(static_cast<Eigen::Index>(k)).transpose();
    if (target != pm.mesh.V.row(v).transpose()) h.target = target;
    p.handles.push_back(std::move(h));
  }
  p.rotations.clear();
  for (size_t r = 0; r < rig.rotation_handles().size(); ++r) {
    const Eigen::Quaterniond& q = rig.handle_rotations()[r];
    p.rotations.push_back({sk.joint(rig.rotation_handles()[r]).name, Eigen::Vector4d(q.x(), q.y(), q.z(), q.w())});
  }
}

Project project_from_rig(const Rig& rig, const std::string& mesh_path, UpAxis up, double metres_per_unit,
                         WeightsSource source) {
  Project p;
  p.mesh_path = fs::absolute(fs::path(mesh_path)).lexically_normal().string();
  p.up = up;
  p.metres_per_unit = metres_per_unit;
  p.weights_source = source;
  update_project_from_rig(p, rig);
  return p;
}

}  // namespace zoo
