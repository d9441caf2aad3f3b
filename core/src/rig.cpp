#include "zoo/rig.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>

#include "fnv_hash.h"
#include "zoo/error.h"
#include "zoo/rigid_fit.h"
#include "zoo/surface_refine.h"
#include "zoo/util.h"

namespace zoo {

struct Rig::Impl {
  Mesh surface;
  Skeleton skeleton;
  PseudoMesh pseudo;
  SkinWeights weights;
  RigOptions options;
  Skinner skinner;
  Points rest_normals;

  std::vector<int> handles;
  // Rotation handles (rig.h): joints, their rotations, the order they are applied in (parents first) and the
  // box vertices they constrain (not position handles; each owned by the first rotation in that order).
  std::vector<int> rot_joints;
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<int> rot_order, rot_vertices, rot_owner;
  std::optional<ArapSolver> arap;  // only with at least one handle or rotation handle
  // Pins: per bone whether the last pose pinned it; the ARAP's constrained set is the handles, then the
  // rotated boxes' vertices, then the pinned bones' other pseudo vertices (at rest).
  std::vector<char> pinned;
  std::vector<int> constrained;
  std::unique_ptr<SurfaceRefiner> refiner;  // built on first refined pose

  Points posed_pseudo, posed_joints, posed_surface, posed_normals;
  std::vector<Eigen::Isometry3d> transforms;
  // Per-bone fit inputs (rest positions gathered once).
  std::vector<Points> bone_rest, bone_posed;
  std::vector<int> bone_parent;
  std::vector<char> held;  // per pseudo vertex: in `constrained` (scratch of fit_bones)

  /// Each bone's rigid transform from the posed pseudo mesh: through its posed joint vertices (its axis onto
  /// the posed head -> tail line, the twist fitted to its box: fit_rigid_transform_through), so a joint held by
  /// a handle ends exactly where its target is, on the bones on both sides of it. A plain Kabsch fit of the
  /// box (what this was) puts the box's centroid right instead and leaves a held foot 1-8% of the leg length
  /// off its target wherever ARAP bends the box (docs/gaits.md). The one thing a rigid bone cannot follow, a
  /// change of its length, is left at the end that is not held (split evenly when both or neither are).
  void fit_bones() {
    held.assign(static_cast<size_t>(pseudo.mesh.V.rows()), 0);
    for (int v : constrained) held[static_cast<size_t>(v)] = 1;
    const Points& rest = pseudo.mesh.V;
    for (int b = 0; b < skeleton.bone_count(); ++b) {
      if (pinned[b]) {
        transforms[b] = Eigen::Isometry3d::Identity();
        continue;
      }
      const auto& vs = pseudo.bone_vertices[b];
      Points& B = bone_posed[b];
      for (size_t k = 0; k < vs.size(); ++k) B.row(static_cast<Eigen::Index>(k)) = posed_pseudo.row(vs[k]);
      const int h = pseudo.joint_vertex[skeleton.bone(b).parent_joint];
      const int t = pseudo.joint_vertex[skeleton.bone(b).child_joint];
      const bool hh = held[static_cast<size_t>(h)], th = held[static_cast<size_t>(t)];
      const double tail_share = hh == th ? 0.5 : th ? 1.0 : 0.0;
      transforms[b] =
          fit_rigid_transform_through(bone_rest[b], B, rest.row(h).transpose(), rest.row(t).transpose(),
                                      posed_pseudo.row(h).transpose(), posed_pseudo.row(t).transpose(), tail_share);
    }
    for (int j = 0; j < skeleton.joint_count(); ++j) posed_joints.row(j) = posed_pseudo.row(pseudo.joint_vertex[j]);
  }
  // posed_surface / posed_normals lag behind `transforms` after pose_bones() / reset_pose() until asked for.
  bool surface_stale = false;
  void skin() {
    // Refined surfaces get their normals from the refined positions below: skinning's would be thrown away.
    skinner.apply(transforms, posed_surface, options.refine_iterations > 0 ? nullptr : &posed_normals);
    const bool pins = options.pin_fixed_bones &&
                      hold_pinned_bones(transforms, weights, surface.V, posed_surface, options.dominant_weight) > 0;
    if (options.refine_iterations > 0) {
      if (!refiner) {
        SurfaceRefineOptions ro;
        ro.dominant_weight = options.dominant_weight;
        refiner = std::make_unique<SurfaceRefiner>(surface, weights, ro);
      }
      refiner->refine(posed_surface, options.refine_iterations);
    }
    if (pins || options.refine_iterations > 0) posed_normals = vertex_normals(posed_surface, surface.F);
    surface_stale = false;
  }
  /// Pins from the targets (handles at their rest position) and the ARAP's constrained set to match.
  void update_pins(const Points& targets, Points& full_targets);
  /// rot_order / rot_vertices / rot_owner from rot_joints and handles.
  void assign_rotation_vertices();
  /// Targets of rot_vertices (rows of `out`, in that order) for the position targets and current rotations.
  void rotation_targets(const Points& targets, Points& out) const;
  void ensure_surface() {
    if (surface_stale) skin();
  }
};

Rig::Rig() : impl_(std::make_unique<Impl>()) {}
Rig::~Rig() = default;
Rig::Rig(Rig&&) noexcept = default;
Rig& Rig::operator=(Rig&&) noexcept = default;

Rig Rig::build(Mesh surface, Skeleton skeleton, const RigOptions& options, const ProgressCallback& progress) {
  validate_mesh(surface, "surface mesh");
  if (skeleton.bone_count() < 1) throw InvalidInput("rig: the skeleton has no bone");
  report_progress(progress, 0.0, "pseudo mesh");
  PseudoMesh pm = build_pseudo_mesh(skeleton, options.pseudo);
  ProgressCallback weights_progress;
  if (progress) weights_progress = [&](double f, std::string_view stage) { return progress(0.02 + 0.96 * f, stage); };
  SkinWeights w = compute_bone_heat_weights(surface, skeleton, options.weights, weights_progress);
  Rig rig = assemble(std::move(surface), std::move(skeleton), std::move(pm), std::move(w), options);
  report_progress(progress, 1.0, "done");
  return rig;
}

namespace {
/// The pseudo mesh belongs to `skeleton`: a vertex per joint, vertices for every bone, finite positions.
void check_pseudo_mesh(const PseudoMesh& pseudo, const Skeleton& skeleton) {
  if (static_cast<int>(pseudo.joint_vertex.size()) != skeleton.joint_count() ||
      static_cast<int>(pseudo.bone_vertices.size()) != skeleton.bone_count())
    throw InvalidInput("rig: the pseudo mesh does not belong to this skeleton (" +
                       std::to_string(pseudo.joint_vertex.size()) + " joints, " +
                       std::to_string(pseudo.bone_vertices.size()) + " bones; the skeleton has " +
                       std::to_string(skeleton.joint_count()) + " and " + std::to_string(skeleton.bone_count()) + ")");
  for (int b = 0; b < skeleton.bone_count(); ++b)
    if (pseudo.bone_vertices[b].empty())
      throw InvalidInput("rig: bone '" + skeleton.joint(skeleton.bone(b).child_joint).name +
                         "' has no pseudo-mesh vertex");
  if (!pseudo.mesh.V.allFinite()) throw InvalidInput("rig: a pseudo-mesh vertex is not finite");
}
}  // namespace

Rig Rig::assemble(Mesh surface, Skeleton skeleton, PseudoMesh pseudo, SkinWeights weights, const RigOptions& options) {
  validate_mesh(surface, "surface mesh");
  if (skeleton.bone_count() < 1) throw InvalidInput("rig: the skeleton has no bone");
  check_pseudo_mesh(pseudo, skeleton);
  if (options.iterations < 0) throw InvalidInput("rig: negative iteration count");
  validate_skin_weights(weights, surface.vertex_count(), skeleton.bone_count());
  Rig rig;
  Impl& m = *rig.impl_;
  m.surface = std::move(surface);
  m.skeleton = std::move(skeleton);
  m.pseudo = std::move(pseudo);
  m.weights = std::move(weights);
  m.options = options;
  rig.init();
  return rig;
}

void Rig::init() {
  Impl& m = *impl_;
  m.rest_normals = vertex_normals(m.surface.V, m.surface.F);
  m.skinner = Skinner(m.surface.V, m.weights, &m.rest_normals, m.options.skinning);
  init_pseudo();
}

void Rig::set_pseudo_mesh(PseudoMesh pseudo, const PseudoMeshOptions& options) {
  check_pseudo_mesh(pseudo, impl_->skeleton);
  impl_->pseudo = std::move(pseudo);
  impl_->options.pseudo = options;
  init_pseudo();
}

void Rig::init_pseudo() {
  Impl& m = *impl_;
  const int nb = m.skeleton.bone_count();
  m.bone_rest.resize(nb);
  m.bone_posed.resize(nb);
  m.bone_parent.assign(nb, -1);
  for (int b = 0; b < nb; ++b) {
    const auto& vs = m.pseudo.bone_vertices[b];
    m.bone_rest[b].resize(static_cast<Eigen::Index>(vs.size()), 3);
    m.bone_posed[b].resize(static_cast<Eigen::Index>(vs.size()), 3);
    for (size_t k = 0; k < vs.size(); ++k)
      m.bone_rest[b].row(static_cast<Eigen::Index>(k)) = m.pseudo.mesh.V.row(vs[k]);
    m.bone_parent[b] = m.skeleton.bone_of_joint(m.skeleton.bone(b).parent_joint);
  }
  m.posed_joints.resize(m.skeleton.joint_count(), 3);
  m.handles.clear();
  m.rot_joints.clear();
  m.rotations.clear();
  m.rot_order.clear();
  m.rot_vertices.clear();
  m.rot_owner.clear();
  m.constrained.clear();
  m.pinned.assign(nb, 0);
  m.arap.reset();
  reset_pose();
}

const Mesh& Rig::surface() const { return impl_->surface; }
const Skeleton& Rig::skeleton() const { return impl_->skeleton; }
const PseudoMesh& Rig::pseudo_mesh() const { return impl_->pseudo; }
const SkinWeights& Rig::weights() const { return impl_->weights; }
const RigOptions& Rig::options() const { return impl_->options; }

void Rig::set_weights(SkinWeights weights) {
  Impl& m = *impl_;
  validate_skin_weights(weights, m.surface.vertex_count(), m.skeleton.bone_count());
  Skinner s(m.surface.V, weights, &m.rest_normals, m.options.skinning);
  m.weights = std::move(weights);
  m.skinner = std::move(s);
  m.refiner.reset();
  m.skin();
}

void Rig::update_weights(const SkinWeights& weights, const std::vector<int>& vertices) {
  Impl& m = *impl_;
  const int n = m.surface.vertex_count(), bones = m.skeleton.bone_count();
  if (weights.vertex_count() != n || weights.bone.rows() != n || weights.influences < 1 ||
      weights.influences > kMaxInfluences || weights.weight.cols() != weights.influences ||
      weights.bone.cols() != weights.influences)
    throw InvalidInput("rig: weights for " + std::to_string(weights.vertex_count()) + " vertices and K " +
                       std::to_string(weights.influences) + ", the surface has " + std::to_string(n) + " vertices");
  for (int v : vertices) {
    if (v < 0 || v >= n) throw InvalidInput("rig: vertex " + std::to_string(v) + " out of range");
    double sum = 0;
    for (int k = 0; k < weights.influences; ++k) {
      const double w = weights.weight(v, k);
      if (!std::isfinite(w) || w < 0 || w > 1 || (w > 0 && (weights.bone(v, k) < 0 || weights.bone(v, k) >= bones)))
        throw InvalidInput("rig: invalid weight of vertex " + std::to_string(v));
      sum += w;
    }
    if (std::abs(sum - 1) > 1e-6)
      throw InvalidInput("rig: weights of vertex " + std::to_string(v) + " do not sum to 1");
  }
  if (weights.influences > m.weights.influences) {  // widen the rig's rows (padding slots hold 0)
    SkinWeights wide = m.weights;
    wide.influences = weights.influences;
    wide.bone.conservativeResize(n, weights.influences);
    wide.weight.conservativeResize(n, weights.influences);
    for (int k = m.weights.influences; k < weights.influences; ++k) {
      wide.bone.col(k).setZero();
      wide.weight.col(k).setZero();
    }
    m.weights = std::move(wide);
  }
  const int K = m.weights.influences;
  for (int v : vertices)
    for (int k = 0; k < K; ++k) {
      const bool in = k < weights.influences;
      m.weights.bone(v, k) = in ? weights.bone(v, k) : 0;
      m.weights.weight(v, k) = in ? weights.weight(v, k) : 0.0;
    }
  m.skinner.update_weights(m.weights, vertices);
  m.refiner.reset();  // it holds the dominated vertices of the old weights
  if (m.options.refine_iterations > 0 || m.options.pin_fixed_bones || m.surface_stale) {
    m.surface_stale = true;
    return;
  }
  m.skinner.apply(m.transforms, vertices, m.posed_surface, &m.posed_normals);
}

void Rig::set_skinning(SkinningMethod method) {
  impl_->options.skinning = method;
  impl_->skinner.set_method(method);
  impl_->skin();
}

void Rig::set_iterations(int iterations) {
  if (iterations < 0) throw InvalidInput("rig: negative iteration count");
  impl_->options.iterations = iterations;
}

void Rig::set_refine_iterations(int iterations) {
  if (iterations < 0) throw InvalidInput("rig: negative refinement iteration count");
  impl_->options.refine_iterations = iterations;
  impl_->surface_stale = true;
}

const std::vector<char>& Rig::pinned_bones() const { return impl_->pinned; }

void Rig::set_pin_fixed_bones(bool on) { impl_->options.pin_fixed_bones = on; }

void Rig::Impl::update_pins(const Points& targets, Points& full_targets) {
  const Points& rest = pseudo.mesh.V;
  const double tol = 1e-7 * std::max(bounding_box_diagonal(rest), 1e-300);
  std::vector<char> fixed_joint(skeleton.joint_count(), 0);
  for (size_t k = 0; k < handles.size(); ++k) {
    if ((targets.row(static_cast<Eigen::Index>(k)) - rest.row(handles[k])).norm() > tol) continue;
    for (int j = 0; j < skeleton.joint_count(); ++j)
      if (pseudo.joint_vertex[j] == handles[k]) fixed_joint[j] = 1;
  }
  const int nb = skeleton.bone_count();
  std::vector<char> pin(nb, 0);
  for (int b = 0; b < nb; ++b) {
    const Bone& bone = skeleton.bone(b);
    const bool leaf = skeleton.children(bone.child_joint).empty();
    pin[b] = options.pin_fixed_bones && fixed_joint[bone.child_joint] && (leaf || fixed_joint[bone.parent_joint]);
  }
  if (pin != pinned || constrained.empty()) {
    std::vector<int> c = handles;
    c.insert(c.end(), rot_vertices.begin(), rot_vertices.end());
    std::vector<char> in(rest.rows(), 0);
    for (int v : c) in[v] = 1;
    for (int b = 0; b < nb; ++b)
      if (pin[b])
        for (int v : pseudo.bone_vertices[b])
          if (!in[v]) in[v] = 1, c.push_back(v);
    if (c != constrained) arap->set_constrained(c);
    constrained = std::move(c);
    pinned = std::move(pin);
  }
  full_targets.resize(static_cast<Eigen::Index>(constrained.size()), 3);
  full_targets.topRows(targets.rows()) = targets;
  if (!rot_vertices.empty()) {
    Points R;
    rotation_targets(targets, R);
    full_targets.middleRows(targets.rows(), R.rows()) = R;
  }
  for (size_t k = handles.size() + rot_vertices.size(); k < constrained.size(); ++k)
    full_targets.row(static_cast<Eigen::Index>(k)) = rest.row(constrained[k]);
}

void Rig::Impl::assign_rotation_vertices() {
  const int nv = static_cast<int>(pseudo.mesh.V.rows());
  std::vector<int> rank(static_cast<size_t>(skeleton.joint_count()), 0);
  const std::vector<int>& topo = skeleton.topological_order();
  for (size_t k = 0; k < topo.size(); ++k) rank[static_cast<size_t>(topo[k])] = static_cast<int>(k);
  rot_order.resize(rot_joints.size());
  for (size_t r = 0; r < rot_joints.size(); ++r) rot_order[r] = static_cast<int>(r);
  std::stable_sort(rot_order.begin(), rot_order.end(), [&](int a, int b) {
    return rank[static_cast<size_t>(rot_joints[static_cast<size_t>(a)])] <
           rank[static_cast<size_t>(rot_joints[static_cast<size_t>(b)])];
  });
  std::vector<char> taken(static_cast<size_t>(nv), 0);
  for (int v : handles) taken[static_cast<size_t>(v)] = 1;
  rot_vertices.clear();
  rot_owner.clear();
  for (int r : rot_order)
    for (int child : skeleton.children(rot_joints[static_cast<size_t>(r)]))
      for (int v : pseudo.bone_vertices[static_cast<size_t>(skeleton.bone_of_joint(child))])
        if (!taken[static_cast<size_t>(v)]) {
          taken[static_cast<size_t>(v)] = 1;
          rot_vertices.push_back(v);
          rot_owner.push_back(r);
        }
}

void Rig::Impl::rotation_targets(const Points& targets, Points& out) const {
  const Points& rest = pseudo.mesh.V;
  out.resize(static_cast<Eigen::Index>(rot_vertices.size()), 3);
  // Where each constrained vertex goes so far (position handles first), for the pivots.
  std::vector<int> handle_row(static_cast<size_t>(rest.rows()), -1), rot_row(static_cast<size_t>(rest.rows()), -1);
  for (size_t k = 0; k < handles.size(); ++k) handle_row[static_cast<size_t>(handles[k])] = static_cast<int>(k);
  size_t next = 0;  // rot_vertices are grouped by owner, in rot_order
  for (int r : rot_order) {
    const int J = rot_joints[static_cast<size_t>(r)];
    const int vj = pseudo.joint_vertex[static_cast<size_t>(J)];
    const Vec3 j_rest = rest.row(vj).transpose();
    Vec3 pivot;
    if (handle_row[static_cast<size_t>(vj)] >= 0) {
      pivot = targets.row(handle_row[static_cast<size_t>(vj)]).transpose();
    } else if (rot_row[static_cast<size_t>(vj)] >= 0) {
      pivot = out.row(rot_row[static_cast<size_t>(vj)]).transpose();
    } else {
      const int pb = skeleton.bone_of_joint(J);
      pivot = pb >= 0 ? Vec3(transforms[static_cast<size_t>(pb)] * j_rest) : Vec3(posed_pseudo.row(vj).transpose());
    }
    const Eigen::Matrix3d R = rotations[static_cast<size_t>(r)].toRotationMatrix();
    for (; next < rot_vertices.size() && rot_owner[next] == r; ++next) {
      const int v = rot_vertices[next];
      out.row(static_cast<Eigen::Index>(next)) = (pivot + R * (rest.row(v).transpose() - j_rest)).transpose();
      rot_row[static_cast<size_t>(v)] = static_cast<int>(next);
    }
  }
}

void Rig::rebuild_solver() {
  Impl& m = *impl_;
  m.assign_rotation_vertices();
  std::vector<int> c = m.handles;
  c.insert(c.end(), m.rot_vertices.begin(), m.rot_vertices.end());
  m.constrained.clear();
  m.pinned.assign(static_cast<size_t>(m.skeleton.bone_count()), 0);
  if (c.empty()) {
    m.arap.reset();
  } else if (m.arap) {
    m.arap->set_constrained(c);
  } else {
    ArapSolver s;
    s.precompute(m.pseudo.mesh.V, m.pseudo.mesh.F, c, m.options.arap);
    m.arap = std::move(s);
  }
  if (m.arap) m.constrained = std::move(c);
}

const std::vector<int>& Rig::handles() const { return impl_->handles; }

void Rig::set_handles(std::vector<int> pseudo_vertices) {
  Impl& m = *impl_;
  const int n = static_cast<int>(m.pseudo.mesh.V.rows());
  std::vector<char> seen(n, 0);
  for (int v : pseudo_vertices) {
    if (v < 0 || v >= n)
      throw InvalidInput("rig: handle vertex " + std::to_string(v) + " is not a pseudo-mesh vertex (0.." +
                         std::to_string(n - 1) + ")");
    if (seen[v]) throw InvalidInput("rig: pseudo-mesh vertex " + std::to_string(v) + " is a handle twice");
    seen[v] = 1;
  }
  m.handles = std::move(pseudo_vertices);
  rebuild_solver();
}

const std::vector<int>& Rig::rotation_handles() const { return impl_->rot_joints; }

void Rig::set_rotation_handles(std::vector<int> joints) {
  Impl& m = *impl_;
  const Skeleton& sk = m.skeleton;
  std::vector<char> seen(static_cast<size_t>(sk.joint_count()), 0);
  for (int j : joints) {
    if (j < 0 || j >= sk.joint_count())
      throw InvalidInput("rig: rotation handle " + std::to_string(j) + " is not a joint (0.." +
                         std::to_string(sk.joint_count() - 1) + ")");
    if (sk.children(j).empty())
      throw InvalidInput("rig: joint '" + sk.joint(j).name + "' has no child bone to rotate (a leaf joint)");
    if (seen[static_cast<size_t>(j)])
      throw InvalidInput("rig: joint '" + sk.joint(j).name + "' is a rotation handle twice");
    seen[static_cast<size_t>(j)] = 1;
  }
  std::vector<Eigen::Quaterniond> q;
  for (int j : joints)
    q.emplace_back(m.transforms[static_cast<size_t>(sk.bone_of_joint(sk.children(j).front()))].rotation());
  m.rot_joints = std::move(joints);
  m.rotations = std::move(q);
  rebuild_solver();
}

int Rig::rotation_handle_of_joint(int joint) const {
  const auto& r = impl_->rot_joints;
  const auto it = std::find(r.begin(), r.end(), joint);
  return it == r.end() ? -1 : static_cast<int>(it - r.begin());
}

const std::vector<Eigen::Quaterniond>& Rig::handle_rotations() const { return impl_->rotations; }

int Rig::handle_of_joint(int joint) const {
  const int v = impl_->pseudo.joint_vertex.at(static_cast<size_t>(joint));
  const auto& h = impl_->handles;
  const auto it = std::find(h.begin(), h.end(), v);
  return it == h.end() ? -1 : static_cast<int>(it - h.begin());
}

Points Rig::handle_positions() const {
  const Impl& m = *impl_;
  Points P(static_cast<Eigen::Index>(m.handles.size()), 3);
  for (size_t k = 0; k < m.handles.size(); ++k) P.row(static_cast<Eigen::Index>(k)) = m.posed_pseudo.row(m.handles[k]);
  return P;
}

PoseStats Rig::pose(const Points& targets, int iterations) { return pose_impl(targets, nullptr, iterations, true); }

PoseStats Rig::pose_bones(const Points& targets, int iterations) {
  return pose_impl(targets, nullptr, iterations, false);
}

PoseStats Rig::pose(const Points& targets, const std::vector<Eigen::Quaterniond>& rotations, int iterations) {
  return pose_impl(targets, &rotations, iterations, true);
}

PoseStats Rig::pose_bones(const Points& targets, const std::vector<Eigen::Quaterniond>& rotations, int iterations) {
  return pose_impl(targets, &rotations, iterations, false);
}

PoseStats Rig::pose_impl(const Points& targets, const std::vector<Eigen::Quaterniond>* rotations, int iterations,
                         bool skin_surface) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  if (targets.rows() != static_cast<Eigen::Index>(m.handles.size()))
    throw InvalidInput("rig: " + std::to_string(targets.rows()) + " targets for " + std::to_string(m.handles.size()) +
                       " handles");
  if (!targets.allFinite()) throw InvalidInput("rig: a handle target is not finite");
  if (rotations) {
    if (rotations->size() != m.rot_joints.size())
      throw InvalidInput("rig: " + std::to_string(rotations->size()) + " rotations for " +
                         std::to_string(m.rot_joints.size()) + " rotation handles");
    for (size_t r = 0; r < rotations->size(); ++r) {
      const double n = (*rotations)[r].norm();
      if (!std::isfinite(n) || !(*rotations)[r].coeffs().allFinite() || n < 1e-12)
        throw InvalidInput("rig: the rotation of joint '" + m.skeleton.joint(m.rot_joints[r]).name +
                           "' is not a finite non-zero quaternion");
    }
    for (size_t r = 0; r < rotations->size(); ++r) m.rotations[r] = (*rotations)[r].normalized();
  }
  PoseStats st;
  if (!m.arap) {
    reset_pose();
    st.total_ms = ms_since(t0);
    return st;
  }
  Points P = m.posed_pseudo;  // warm start; solve() fails before touching it on bad input
  Points full_targets;
  m.update_pins(targets, full_targets);
  const ArapSolveStats as = m.arap->solve(full_targets, P, iterations < 0 ? m.options.iterations : iterations);
  m.posed_pseudo = std::move(P);
  st.arap_ms = ms_since(t0);
  st.iterations = as.iterations;
  st.energy = as.energy.back();
  const auto t1 = std::chrono::steady_clock::now();
  m.fit_bones();
  st.fit_ms = ms_since(t1);
  if (skin_surface) {
    const auto t2 = std::chrono::steady_clock::now();
    m.skin();
    st.skin_ms = ms_since(t2);
  } else {
    m.surface_stale = true;  // skinned by posed_surface() / posed_normals() when somebody asks
  }
  st.total_ms = ms_since(t0);
  return st;
}

void Rig::reset_pose() {
  Impl& m = *impl_;
  m.posed_pseudo = m.pseudo.mesh.V;
  m.transforms.assign(m.skeleton.bone_count(), Eigen::Isometry3d::Identity());
  if (m.refiner) m.refiner->reset();
  for (int j = 0; j < m.skeleton.joint_count(); ++j)
    m.posed_joints.row(j) = m.posed_pseudo.row(m.pseudo.joint_vertex[j]);
  if (m.arap) m.arap->reset_rotations();
  m.surface_stale = true;  // the rest surface is skinned on demand (bake resets, then poses bones only)
}

void Rig::set_bone_pose(const std::vector<Eigen::Isometry3d>& T) {
  Impl& m = *impl_;
  const Skeleton& sk = m.skeleton;
  if (static_cast<int>(T.size()) != sk.bone_count())
    throw InvalidInput("rig: " + std::to_string(T.size()) + " bone transforms for " + std::to_string(sk.bone_count()) +
                       " bones");
  for (size_t b = 0; b < T.size(); ++b)
    if (!T[b].matrix().allFinite())
      throw InvalidInput("rig: the transform of bone " + std::to_string(b) + " is not finite");
  m.transforms = T;
  const Points& rest = m.pseudo.mesh.V;
  for (Eigen::Index v = 0; v < rest.rows(); ++v) {
    const auto& bones = m.pseudo.vertex_bones[static_cast<size_t>(v)];
    if (!bones.empty())
      m.posed_pseudo.row(v) = (T[static_cast<size_t>(bones[0])] * Vec3(rest.row(v).transpose())).transpose();
  }
  for (int j = 0; j < sk.joint_count(); ++j) {
    int b = sk.bone_of_joint(j);
    if (b < 0 && !sk.children(j).empty()) b = sk.bone_of_joint(sk.children(j)[0]);
    const Vec3 p = sk.joint(j).position;
    const Vec3 q = b >= 0 ? Vec3(T[static_cast<size_t>(b)] * p) : p;
    m.posed_joints.row(j) = q.transpose();
    m.posed_pseudo.row(m.pseudo.joint_vertex[static_cast<size_t>(j)]) = q.transpose();
  }
  if (m.arap) m.arap->reset_rotations();
  m.surface_stale = true;
}

bool Rig::PoseState::same_bits(const PoseState& o) const {
  // bytes == 0: an empty vector's data() may be null, which memcmp must not get (UBSan).
  auto same = [](const auto& a, const auto& b, size_t bytes) { return bytes == 0 || std::memcmp(a, b, bytes) == 0; };
  return pseudo.rows() == o.pseudo.rows() && rotations.size() == o.rotations.size() &&
         quaternions.size() == o.quaternions.size() &&
         same(pseudo.data(), o.pseudo.data(), sizeof(double) * static_cast<size_t>(pseudo.size())) &&
         same(rotations.data(), o.rotations.data(), sizeof(Eigen::Matrix3d) * rotations.size()) &&
         same(quaternions.data(), o.quaternions.data(), sizeof(Eigen::Quaterniond) * quaternions.size());
}

std::uint64_t Rig::PoseState::hash() const {
  detail::Fnv f;
  f.bytes(pseudo.data(), sizeof(double) * static_cast<size_t>(pseudo.size()));
  f.bytes(rotations.data(), sizeof(Eigen::Matrix3d) * rotations.size());
  f.bytes(quaternions.data(), sizeof(Eigen::Quaterniond) * quaternions.size());
  return f.h;
}

Rig::PoseState Rig::pose_state() const {
  const Impl& m = *impl_;
  PoseState s;
  s.pseudo = m.posed_pseudo;
  if (m.arap) {
    s.rotations = m.arap->rotations();
    s.quaternions = m.arap->rotation_quaternions();
  }
  return s;
}

void Rig::set_pose_state(const PoseState& s) {
  Impl& m = *impl_;
  if (s.pseudo.rows() != m.posed_pseudo.rows() || s.pseudo.cols() != 3 || !s.pseudo.allFinite())
    throw InvalidInput("rig: a pose state of " + std::to_string(s.pseudo.rows()) + " positions for " +
                       std::to_string(m.posed_pseudo.rows()) + " pseudo vertices");
  if (m.arap) m.arap->set_rotations(s.rotations, s.quaternions);
  m.posed_pseudo = s.pseudo;
  m.fit_bones();
  m.surface_stale = true;
}

void Rig::translate_pose(const Vec3& t) {
  if (!t.allFinite()) throw InvalidInput("rig: translation is not finite");
  Impl& m = *impl_;
  m.posed_pseudo.rowwise() += t.transpose();
  m.posed_joints.rowwise() += t.transpose();
  for (Eigen::Isometry3d& T : m.transforms) T.pretranslate(t);
  m.surface_stale = true;
}

const Points& Rig::posed_pseudo() const { return impl_->posed_pseudo; }
const Points& Rig::posed_joints() const { return impl_->posed_joints; }
const Points& Rig::posed_surface() const {
  impl_->ensure_surface();
  return impl_->posed_surface;
}
const Points& Rig::posed_normals() const {
  impl_->ensure_surface();
  return impl_->posed_normals;
}
const std::vector<Eigen::Isometry3d>& Rig::bone_transforms() const { return impl_->transforms; }

Eigen::Isometry3d Rig::bone_rest_frame(int bone) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = impl_->skeleton.joint(impl_->skeleton.bone(bone).parent_joint).position;
  return T;
}

int Rig::bone_parent(int bone) const { return impl_->bone_parent.at(static_cast<size_t>(bone)); }

Points Rig::skin(const std::vector<Eigen::Isometry3d>& bone_transforms) const {
  Points out;
  impl_->skinner.apply(bone_transforms, out, nullptr);
  if (impl_->options.pin_fixed_bones)
    hold_pinned_bones(bone_transforms, impl_->weights, impl_->surface.V, out, impl_->options.dominant_weight);
  return out;
}

ExportScene make_export_scene(const Rig& rig, const std::vector<std::vector<Eigen::Isometry3d>>& frames, double fps,
                              int first_frame, UpAxis up, double metres_per_unit, const std::string& name,
                              bool baked_vertices, int refine_iterations) {
  ExportScene s;
  s.name = name;
  s.up = up;
  s.metres_per_unit = metres_per_unit;
  s.V = rig.surface().V;
  s.F = rig.surface().F;
  s.N = vertex_normals(s.V, s.F);
  s.influence_bone = rig.weights().bone;
  s.influence_weight = rig.weights().weight;
  const Skeleton& sk = rig.skeleton();
  for (int b = 0; b < sk.bone_count(); ++b) {
    const Bone& bone = sk.bone(b);
    ExportBone eb;
    eb.name = sk.joint(bone.child_joint).name;
    eb.parent = rig.bone_parent(b);
    eb.bind_global = rig.bone_rest_frame(b);
    if (bone.parent_joint == sk.root()) eb.head_joint = sk.joint(bone.parent_joint).name;
    if (sk.children(bone.child_joint).empty()) eb.tail = sk.joint(bone.child_joint).position;
    s.bones.push_back(std::move(eb));
  }
  s.fps = fps;
  s.first_frame = first_frame;
  s.frames.reserve(frames.size());
  if (baked_vertices) s.baked_vertices.reserve(frames.size());
  std::unique_ptr<SurfaceRefiner> refiner;
  if (baked_vertices && refine_iterations > 0) {
    SurfaceRefineOptions ro;
    ro.dominant_weight = rig.options().dominant_weight;
    refiner = std::make_unique<SurfaceRefiner>(rig.surface(), rig.weights(), ro);
  }
  for (const auto& T : frames) {
    if (static_cast<int>(T.size()) != sk.bone_count())
      throw InvalidInput("export: a frame has " + std::to_string(T.size()) + " bone transforms for " +
                         std::to_string(sk.bone_count()) + " bones");
    std::vector<Eigen::Isometry3d> global(T.size());
    for (size_t b = 0; b < T.size(); ++b) global[b] = T[b] * s.bones[b].bind_global;
    s.frames.push_back(std::move(global));
    if (baked_vertices) {
      s.baked_vertices.push_back(rig.skin(T));
      if (refiner) refiner->refine(s.baked_vertices.back(), refine_iterations);
    }
  }
  return s;
}

bool rig_fits(const Rig& rig, const Mesh& surface, const Skeleton& skeleton) {
  const Mesh& s = rig.surface();
  return s.V.rows() == surface.V.rows() && s.F.rows() == surface.F.rows() && s.V == surface.V && s.F == surface.F &&
         rig.skeleton() == skeleton;
}

}  // namespace zoo
