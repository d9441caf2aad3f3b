// The automatic skeleton (auto_skeleton.h): curve skeleton → body plan → named joints inside the mesh.
#include "zoo/auto_skeleton.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "auto_skeleton_graph.h"
#include "principal_frame.h"
#include "zoo/error.h"
#include "zoo/mesh_raycast.h"
#include "zoo/volume_snap.h"

namespace zoo {
namespace {

using detail::BodyPlan;
using detail::Branch;
using detail::SkeletonTree;

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Vec3 node(const SkeletonTree& t, int i) { return t.nodes.row(i).transpose(); }

// Position and unit tangent at arc length s along a node path (clamped to the path).
struct PathPoint {
  Vec3 p, tangent;
};
PathPoint point_at(const SkeletonTree& t, const std::vector<int>& path, double s) {
  if (path.size() == 1) return {node(t, path[0]), Vec3::UnitY()};
  double acc = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec3 a = node(t, path[i - 1]), b = node(t, path[i]);
    const double L = (b - a).norm();
    if (acc + L >= s || i + 1 == path.size()) {
      const double u = L > 0 ? std::clamp((s - acc) / L, 0.0, 1.0) : 0.0;
      // The tangent over a few nodes around the segment (the flow's curve zigzags a little).
      const size_t i0 = i >= 3 ? i - 3 : 0, i1 = std::min(path.size() - 1, i + 2);
      Vec3 d = node(t, path[i1]) - node(t, path[i0]);
      if (d.norm() == 0) d = b - a;
      return {a + u * (b - a), d.norm() > 0 ? Vec3(d.normalized()) : Vec3::UnitY()};
    }
    acc += L;
  }
  return {node(t, path.back()), Vec3::UnitY()};
}

// Arc length from the start of `path` to the node `v` on it (-1 if absent).
double arc_to(const SkeletonTree& t, const std::vector<int>& path, int v) {
  double acc = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    if (i > 0) acc += (node(t, path[i]) - node(t, path[i - 1])).norm();
    if (path[i] == v) return acc;
  }
  return -1;
}

class JointBuilder {
 public:
  // `up` fixes the cross-sections' frames (volume_snap.h), so a rotated mesh gets the rotated joints.
  JointBuilder(const SkeletonTree& t, const MeshRayCaster& caster, const Vec3& up) : t_(t), caster_(caster), up_(up) {}
  // Adds a joint at arc length s of `path` under `parent` (a name, "" for the root).
  void add(const std::string& name, const std::string& parent, const std::vector<int>& path, double s) {
    add_at(name, parent, path, point_at(t_, path, s));
  }
  // Adds the joint at the end of a limb (a foot, a hand). Mean curvature flow pulls a branch's tip back from
  // the surface by about the limb's radius (more where the foot turns: a hoof, a paw lying flat), so the
  // joint is placed from the limb's own surface instead: among the mesh vertices nearest to the distal half
  // of the path (and within half the path's length of its tip), the one farthest along the limb's last
  // direction (from 75% of the path to its tip), then the one farthest from the parent joint along the
  // direction to that one, is the extremity (the sole, the toe's tip); the joint lies on the bone from the
  // parent joint to it, half the end's radius short of it (inside; snapped within that radius if not).
  // `down` (non-zero): a stub, a leg as long as it is thick, whose path's direction says little: its
  // extremity is first the lowest point of its surface (the sole of a ball foot), its surface is looked for
  // up to the end's radius further from the tip, and the joint sits a quarter of that radius short of it.
  void add_end(const std::string& name, const std::string& parent, const std::vector<int>& path,
               const Vec3& down = Vec3::Zero()) {
    PathPoint pp = point_at(t_, path, 1e300);
    const double L = t_.length(path);
    // The end's radius: the median over the distal quarter of the path (a single tip node's radius is noise:
    // few surface vertices collapse onto it).
    std::vector<double> tip_radii;
    double arc_left = L;
    for (size_t k = path.size(); k-- > 0;) {
      tip_radii.push_back(t_.radius[static_cast<size_t>(path[k])]);
      if (k == 0) break;
      arc_left -= (node(t_, path[k]) - node(t_, path[k - 1])).norm();
      if (arc_left < 0.75 * L) break;
    }
    std::nth_element(tip_radii.begin(), tip_radii.begin() + static_cast<long>(tip_radii.size() / 2), tip_radii.end());
    const double r = tip_radii[tip_radii.size() / 2];
    Vec3 dir = down.norm() > 0 ? down : Vec3(pp.p - point_at(t_, path, 0.75 * L).p);
    if (path.size() < 2 || !(dir.norm() > 0)) {
      add_at(name, parent, path, pp);
      return;
    }
    dir.normalize();
    std::vector<char> distal(static_cast<size_t>(t_.node_count()), 0);
    double arc = 0;
    for (size_t i = 0; i < path.size(); ++i) {
      if (i > 0) arc += (node(t_, path[i]) - node(t_, path[i - 1])).norm();
      if (arc >= 0.5 * L) distal[static_cast<size_t>(path[i])] = 1;
    }
    // The limb's own surface near its end (a stub's surface lies about its radius from the tip).
    const bool stub = down.norm() > 0;
    const double reach = stub ? 0.5 * L + r : 0.5 * L;
    const Points& V = caster_.mesh().V;
    std::vector<Eigen::Index> own;
    for (Eigen::Index i = 0; i < V.rows(); ++i) {
      const Vec3 v = V.row(i).transpose();
      if ((v - pp.p).norm() > reach || (v - pp.p).dot(dir) < -r) continue;
      Eigen::Index nearest = 0;
      (t_.nodes.rowwise() - v.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
      if (distal[static_cast<size_t>(nearest)]) own.push_back(i);
    }
    auto farthest = [&](const Vec3& d) {
      Eigen::Index best = own.front();
      for (Eigen::Index i : own)
        if (V.row(i).dot(d) > V.row(best).dot(d)) best = i;
      return Vec3(V.row(best).transpose());
    };
    if (!own.empty()) {
      // The last bone points at the extremity: farthest along the limb's last direction, then farthest along
      // the direction from the parent joint (the ankle, the wrist) to it.
      const Vec3 from = joints_[static_cast<size_t>(index_.at(parent))].position;
      Vec3 e = farthest(dir);
      if ((e - from).norm() > 0) e = farthest((e - from).normalized());
      const Vec3 bone = e - from;
      const double back = (stub ? 0.25 : 0.5) * r;  // how far short of the extremity the joint sits
      if (bone.norm() > 2 * back) {
        Vec3 q = e - back * bone.normalized();
        if (!inside_volume(caster_, q)) q = snap_inside(caster_, q, bone, r, up_);
        if (inside_volume(caster_, q)) {
          push(name, parent, q);
          return;
        }
      }
    }
    add_at(name, parent, path, pp);
  }
  void add_at(const std::string& name, const std::string& parent, const std::vector<int>& path, const PathPoint& pp) {
    // Bounded moves: a point of a thin part (a tail) must not jump into the body beside it, nor a limb's
    // joint near its root into the torso's middle (a section much wider than the limb is not the limb's).
    int nearest = path[0];
    for (int v : path)
      if ((node(t_, v) - pp.p).norm() < (node(t_, nearest) - pp.p).norm()) nearest = v;
    const double r = t_.radius[static_cast<size_t>(nearest)];
    const double max_move = 3.0 * r;
    Vec3 q = centre_in_cross_section(caster_, pp.p, pp.tangent, 2, max_move, 6.0 * r, up_);
    if (!inside_volume(caster_, q)) q = snap_inside(caster_, pp.p, pp.tangent, max_move, up_);
    if (!inside_volume(caster_, q))
      q = snap_inside(caster_, pp.p, pp.tangent, std::numeric_limits<double>::infinity(), up_);
    push(name, parent, q);
  }
  void push(const std::string& name, const std::string& parent, const Vec3& q) {
    Joint j;
    j.name = name;
    j.position = q;
    j.parent = parent.empty() ? -1 : index_.at(parent);
    index_[name] = static_cast<int>(joints_.size());
    joints_.push_back(std::move(j));
  }
  bool has(const std::string& name) const { return index_.count(name) > 0; }
  std::vector<Joint> take() { return std::move(joints_); }

 private:
  const SkeletonTree& t_;
  const MeshRayCaster& caster_;
  Vec3 up_;
  std::vector<Joint> joints_;
  std::map<std::string, int> index_;
};

std::string numbered(const std::string& base, int k, int count) {
  if (count == 1) return base;
  char buf[16];
  std::snprintf(buf, sizeof buf, ".%03d", k);
  return base + buf;
}

// Skeleton joints along the body plan (auto_skeleton.h, step 6).
std::vector<Joint> joints_from_plan(const SkeletonTree& t, const BodyPlan& plan, const SymmetryPlane& plane,
                                    const MeshRayCaster& caster) {
  JointBuilder jb(t, caster, -plan.down);
  const Vec3 up = -plan.down;
  const double spine_len = t.length(plan.spine);
  const double unit = std::max(spine_len / 3.0, 1e-9);
  jb.add("pelvis", "", plan.spine, 0);
  jb.add("spine.001", "pelvis", plan.spine, spine_len / 3);
  jb.add("spine.002", "spine.001", plan.spine, 2 * spine_len / 3);
  jb.add("chest", "spine.002", plan.spine, spine_len);

  // Head path: the head at the most distal side branch's attach node beyond 30% of the path, else at 70%.
  const double LH = t.length(plan.head);
  double a_head = -1;
  for (const Branch& b : plan.head_branches) {
    const double a = arc_to(t, plan.head, b.nodes.front());
    if (a > 0.3 * LH) a_head = std::max(a_head, a);
  }
  if (a_head < 0) a_head = 0.7 * LH;
  std::string parent = "chest";
  if (LH > 0) {
    const int necks = std::clamp(static_cast<int>(std::lround(a_head / (1.5 * unit))), 1, 4);
    for (int k = 1; k <= necks; ++k) {
      const std::string name = numbered("neck", k, necks);
      jb.add(name, parent, plan.head, a_head * k / (necks + 1.0));
      parent = name;
    }
    jb.add("head", parent, plan.head, a_head);
    const double distal = LH - a_head;
    int head_node = plan.head.back();
    for (int v : plan.head)
      if (arc_to(t, plan.head, v) >= a_head) {
        head_node = v;
        break;
      }
    const double r_head = t.radius[static_cast<size_t>(head_node)];
    if (distal > 2.5 * r_head) {
      const int n = std::clamp(static_cast<int>(std::lround(distal / (0.5 * unit))), 2, 6);
      std::string p = "head";
      for (int k = 1; k <= n; ++k) {
        const std::string name = numbered("trunk", k, n);
        jb.add(name, p, plan.head, a_head + distal * (0.95 * k / n));
        p = name;
      }
    } else if (distal > 0) {
      jb.add("snout", "head", plan.head, a_head + 0.85 * distal);
    }
    // Side branches: mirrored pairs get .L/.R; ears point more up than forward, horns more forward.
    std::vector<char> used(plan.head_branches.size(), 0);
    std::map<std::string, int> counts;
    const Vec3 left = up.cross(plan.forward);
    for (size_t i = 0; i < plan.head_branches.size(); ++i) {
      if (used[i]) continue;
      const Branch& b = plan.head_branches[i];
      const Vec3 tip = node(t, b.nodes.back()), base = node(t, b.nodes.front());
      const Vec3 dir = tip - base;
      const std::string kind = dir.dot(up) > dir.dot(plan.forward) ? "ear" : "horn";
      int twin = -1;
      double best = 0.25 * std::max(b.length, 1e-12) + 0.1 * spine_len;
      for (size_t k = i + 1; k < plan.head_branches.size(); ++k) {
        if (used[k]) continue;
        const Vec3 other = node(t, plan.head_branches[k].nodes.back());
        const double d = (plane.reflect(tip) - other).norm();
        if (plane.signed_distance(tip) * plane.signed_distance(other) < 0 && d < best)
          best = d, twin = static_cast<int>(k);
      }
      const int c = ++counts[kind];
      const std::string base_name = c == 1 ? kind : numbered(kind, c, 2);
      if (twin >= 0) {
        used[static_cast<size_t>(twin)] = 1;
        const Branch& o = plan.head_branches[static_cast<size_t>(twin)];
        const bool i_left = (tip - plane.point).dot(left) > (node(t, o.nodes.back()) - plane.point).dot(left);
        const Branch& L = i_left ? b : o;
        const Branch& R = i_left ? o : b;
        jb.add(base_name + ".L", "head", L.nodes, 0.9 * L.length);
        jb.add(base_name + ".R", "head", R.nodes, 0.9 * R.length);
      } else {
        jb.add(base_name, "head", b.nodes, 0.9 * b.length);
      }
      used[i] = 1;
    }
  }

  // Tail: from just out of the pelvis to its tip.
  const double LT = t.length(plan.tail);
  const double r_hind = t.radius[static_cast<size_t>(plan.hind_girdle)];
  if (LT > r_hind) {
    const double start = 0.5 * r_hind;
    const int n = std::clamp(static_cast<int>(std::lround((LT - start) / unit)), 1, 8);
    std::string p = "pelvis";
    for (int k = 1; k <= n; ++k) {
      const std::string name = numbered("tail", k, std::max(n, 2));
      jb.add(name, p, plan.tail, start + (0.97 * LT - start) * k / n);
      p = name;
    }
  }

  // Legs: hind pelvis.L → thigh.L → shin.L → foot.L, front shoulder.L → upperarm.L → forearm.L → hand.L.
  static const char* kHind[4] = {"pelvis", "thigh", "shin", "foot"};
  static const char* kFront[4] = {"shoulder", "upperarm", "forearm", "hand"};
  for (int k = 0; k < 4; ++k) {
    const detail::Leg& leg = plan.legs[k];
    const bool hind = k < 2;
    const char* const* names = hind ? kHind : kFront;
    const std::string side = leg.left ? ".L" : ".R";
    const double L = leg.path.length;
    const double r_g = t.radius[static_cast<size_t>(leg.path.nodes.front())];
    // The hip just out of the girdle or where the leg's own branch begins, whichever is further.
    const double a0 = std::max(leg.stem, std::min(0.6 * r_g, 0.3 * L));
    const double at[4] = {a0, a0 + 0.4 * (L - a0), a0 + 0.75 * (L - a0), L};
    std::string p = hind ? "pelvis" : "chest";
    for (int j = 0; j < 4; ++j) {
      const std::string name = std::string(names[j]) + side;
      if (j == 3) {
        jb.add_end(name, p, leg.path.nodes, leg.stub ? plan.down : Vec3::Zero());
      } else {
        jb.add(name, p, leg.path.nodes, at[j]);
      }
      p = name;
    }
  }
  return jb.take();
}

// Down candidates: the given one first, then the six signed axes of the caller's frame (without the given
// one), in the working frame (`to_world` maps it to the caller's).
std::vector<Vec3> down_candidates(const Vec3& up, const Eigen::Matrix3d& to_world) {
  std::vector<Vec3> out{-up.normalized()};
  for (int a = 0; a < 3; ++a)
    for (double s : {-1.0, 1.0}) {
      const Vec3 d = to_world.transpose() * (s * Vec3::Unit(a));
      if (d.dot(out.front()) < 0.999) out.push_back(d);
    }
  return out;
}

AutoSkeletonResult auto_skeleton_in_frame(const Mesh& mesh, const AutoSkeletonOptions& options,
                                          const ProgressCallback& progress, const Eigen::Matrix3d& to_world);

}  // namespace

const char* body_plan_name(BodyPlanKind kind) {
  switch (kind) {
    case BodyPlanKind::Quadruped: return "quadruped";
    case BodyPlanKind::Upright: return "upright";
    case BodyPlanKind::Template: return "template";
  }
  return "?";
}

std::string axis_name(const Vec3& d) {
  const Vec3 u = d.normalized();
  static const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    if (std::abs(u[a]) > 0.999) return std::string(u[a] > 0 ? "+" : "-") + names[a];
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", u.x(), u.y(), u.z());
  return buf;
}

AutoSkeletonResult auto_skeleton(const Mesh& mesh, const AutoSkeletonOptions& options,
                                 const ProgressCallback& progress) {
  validate_mesh(mesh, "automatic skeleton input");
  if (!(options.up.norm() > 0) || !options.up.allFinite())
    throw InvalidInput("automatic skeleton: up must be a non-zero vector");
  if (!options.forward.allFinite()) throw InvalidInput("automatic skeleton: forward is not finite");
  if (!(options.spur_factor >= 0)) throw InvalidInput("automatic skeleton: spur_factor must be >= 0");
  // The heading does not matter: the mesh is turned about the given up so that its longest horizontal
  // principal axis (signed by the shape, principal_frame.h) lies along a direction fixed by the up alone,
  // worked on there (quantised: copies at other headings give the same coordinates, bit for bit almost
  // always) and the result turned back. The body plan's forward comes from the symmetry plane and the head
  // end, never from a coordinate axis.
  const Vec3 up = options.up.normalized();
  const Vec3 centre = mesh.V.colwise().mean().transpose();
  const Points flat = (mesh.V.rowwise() - centre.transpose()) * (Eigen::Matrix3d::Identity() - up * up.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(flat.transpose() * flat);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // caller's frame -> working frame
  if (es.info() == Eigen::Success && es.eigenvectors().allFinite()) {
    Vec3 e1 = es.eigenvectors().col(2);
    e1 = (e1 - e1.dot(up) * up).normalized();
    if (e1.allFinite()) {
      e1 *= detail::shape_sign(mesh.V, centre, e1);
      const Vec3 h0 = up.unitOrthogonal();
      R = Eigen::AngleAxisd(std::atan2(e1.cross(h0).dot(up), e1.dot(h0)), up).toRotationMatrix();
    }
  }
  Mesh work = mesh;
  // About the centroid, at the origin: a mirrored copy then lands on the exact mirror image of the original's
  // working mesh (a coordinate flip for an axis up), not on a mirror image shifted by the centroids'
  // difference, which rounds differently (the symmetry plane moved, and with it the sitting bear's girdles).
  work.V = ((mesh.V.rowwise() - centre.transpose()) * R.transpose()).eval();
  detail::quantize(work.V, 36);
  AutoSkeletonOptions o = options;
  o.up = up;
  o.forward = R * options.forward;
  AutoSkeletonResult res = auto_skeleton_in_frame(work, o, progress, R.transpose());
  // Back to the caller's frame.
  const Eigen::Matrix3d Rt = R.transpose();
  std::vector<Joint> joints = res.skeleton.joints();
  for (Joint& j : joints) j.position = Rt * j.position + centre;
  res.skeleton = Skeleton(std::move(joints));
  res.up = Rt * res.up;
  res.forward = Rt * res.forward;
  if (res.suggested_up) res.suggested_up = Vec3(Rt * *res.suggested_up);
  res.symmetry.point = Rt * res.symmetry.point + centre;
  res.symmetry.normal = Rt * res.symmetry.normal;
  return res;
}

namespace {

AutoSkeletonResult auto_skeleton_in_frame(const Mesh& mesh, const AutoSkeletonOptions& options,
                                          const ProgressCallback& progress, const Eigen::Matrix3d& to_world) {
  const auto t0 = std::chrono::steady_clock::now();
  AutoSkeletonResult res;
  const ProgressCallback sub = [&](double f, std::string_view stage) { return !progress || progress(0.8 * f, stage); };
  const CurveSkeleton cs = compute_curve_skeleton(mesh, options.curve, sub, &res.stats.curve);

  auto t = std::chrono::steady_clock::now();
  report_progress(progress, 0.8, "body plan");
  const SkeletonTree tree = detail::make_tree(cs, options.spur_factor);
  const std::vector<Branch> branches = detail::terminal_branches(tree);
  res.stats.tree_nodes = tree.node_count();
  res.stats.terminal_branches = static_cast<int>(branches.size());
  const MeshRayCaster caster(mesh);
  const Vec3 given_up = options.up.normalized();
  Vec3 forward_hint = options.forward - options.forward.dot(given_up) * given_up;
  if (forward_hint.norm() < 1e-9) forward_hint = Vec3::Zero();

  struct Trial {
    Vec3 up;
    SymmetryPlane plane;
    std::optional<BodyPlan> plan;
    std::string why;
  };
  std::vector<Trial> trials;
  double symmetry_ms = 0;
  for (const Vec3& down : down_candidates(given_up, to_world)) {
    if (options.trust_up && !trials.empty()) break;
    Trial tr;
    tr.up = -down;
    const auto ts = std::chrono::steady_clock::now();
    bool reused = false;
    for (const Trial& o : trials)
      if (std::abs(o.up.dot(tr.up)) > 0.999) tr.plane = o.plane, reused = true;
    if (!reused) {
      SymmetryOptions so;
      so.up = tr.up;
      tr.plane = find_symmetry_plane(mesh, so);
    }
    symmetry_ms += ms_since(ts);
    // The forward hint belongs to the given up; for another up it only decides the head end.
    tr.plan = detail::find_body_plan(tree, branches, tr.plane, down, forward_hint, &tr.why);
    trials.push_back(std::move(tr));
    report_progress(progress, 0.8 + 0.02 * static_cast<double>(trials.size()), "body plan");
  }
  // No plan with limbs longer than they are thick along any axis: short thick legs (stubs) count too.
  bool stub_legs = false;
  if (std::none_of(trials.begin(), trials.end(), [](const Trial& x) { return x.plan.has_value(); })) {
    for (Trial& x : trials) {
      std::string why;
      x.plan = detail::find_body_plan(tree, branches, x.plane, -x.up, forward_hint, &why, true);
      stub_legs = stub_legs || x.plan.has_value();
    }
  }
  res.stats.symmetry_ms = symmetry_ms;
  size_t chosen = 0;
  if (!options.trust_up) {
    size_t best = 0;
    for (size_t i = 1; i < trials.size(); ++i)
      if (trials[i].plan && (!trials[best].plan || trials[i].plan->score > trials[best].plan->score)) best = i;
    const double given_score = trials[0].plan ? trials[0].plan->score : -2.0;
    // Another axis' legs point down clearly (or at all, where the given up's point up: splayed stub legs, as
    // the elk's, align with down by only about 0.5), and clearly better than the given up's.
    const double clear = given_score < 0 ? 0.25 : 0.5;
    if (best != 0 && trials[best].plan && trials[best].plan->score > clear && given_score < 0.25 &&
        trials[best].plan->score >= given_score + 0.3) {
      chosen = best;
      res.suggested_up = trials[best].up;
    }
  }
  const Trial& tr = trials[chosen];
  res.up = tr.up;
  res.symmetry = tr.plane;
  res.stats.analysis_ms = ms_since(t) - symmetry_ms;
  report_progress(progress, 0.92, "placing joints");

  t = std::chrono::steady_clock::now();
  std::string up_note;
  if (res.suggested_up)
    up_note = "; the legs point down along " + axis_name(to_world * -tr.up) + ", not along " +
              axis_name(to_world * -given_up) + ": up " + axis_name(to_world * tr.up) +
              " used (suggested up axis: " + axis_name(to_world * tr.up) + ")";
  // A biped stands on its hind legs: an upright plan (front limbs off the ground) whose hind girdle stands more
  // than half the hind legs' length above their feet. A sitting animal rests on its haunches, its hind legs
  // along the ground; it keeps its body plan.
  bool biped = false, upright = false;  // upright: the front feet well above the hind feet
  double hind_down = 0;
  if (tr.plan) {
    const BodyPlan& plan = *tr.plan;
    const Eigen::VectorXd B = mesh.V * tr.up;
    const double height = B.maxCoeff() - B.minCoeff();
    const double hind_foot = std::min(node(tree, plan.legs[0].path.nodes.back()).dot(tr.up),
                                      node(tree, plan.legs[1].path.nodes.back()).dot(tr.up));
    const double front_foot = std::min(node(tree, plan.legs[2].path.nodes.back()).dot(tr.up),
                                       node(tree, plan.legs[3].path.nodes.back()).dot(tr.up));
    // How far the hind girdle stands above the hind feet, in hind leg lengths.
    for (int k = 0; k < 2; ++k) {
      const Vec3 d = node(tree, plan.legs[k].path.nodes.back()) - node(tree, plan.legs[k].path.nodes.front());
      hind_down += -d.dot(tr.up) / std::max(plan.legs[k].path.length, 1e-12) / 2;
    }
    upright = front_foot - hind_foot > 0.25 * height;
    biped = upright && hind_down > 0.5;
  }
  if (tr.plan && !biped) {
    const BodyPlan& plan = *tr.plan;
    res.skeleton = Skeleton(joints_from_plan(tree, plan, tr.plane, caster));
    res.forward = plan.forward;
    res.legs = 4;
    res.leg_alignment = plan.score;
    res.kind = upright ? BodyPlanKind::Upright : BodyPlanKind::Quadruped;
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "%s body plan: spine, 4 legs (alignment with down %.2f; hips %.2f hind leg lengths above the "
                  "feet), head path with %d side branch(es), %s; symmetry confidence %.2f",
                  res.kind == BodyPlanKind::Quadruped
                      ? "quadruped"
                      : "upright (sitting: front legs off the ground, hind legs along it)",
                  plan.score, hind_down, static_cast<int>(plan.head_branches.size()),
                  tree.length(plan.tail) > 0 ? "a tail" : "no tail", tr.plane.confidence);
    res.message =
        std::string(buf) + (stub_legs ? "; short legs (as long as they are thick)" : "") + "; " + plan.note + up_note;
  } else {
    // Fallback: a template.
    res.kind = BodyPlanKind::Template;
    std::optional<SkeletonTemplate> tmpl = options.fallback;
    const Vec3 up = res.up;
    Vec3 fwd = forward_hint.norm() > 0 ? forward_hint : Vec3(tr.plane.normal.cross(up));
    fwd -= fwd.dot(up) * up;
    if (fwd.norm() < 1e-9) fwd = up.unitOrthogonal();
    fwd.normalize();
    const Points S = sample_surface(mesh, 2000);
    const Eigen::VectorXd h = S * up, f = S * fwd;
    if (forward_hint.norm() == 0) {
      // Feet point forward: the lowest 10% of the surface lies ahead of the rest.
      const double cut = h.minCoeff() + 0.1 * (h.maxCoeff() - h.minCoeff());
      double low = 0, all = f.mean();
      int n = 0;
      for (Eigen::Index i = 0; i < S.rows(); ++i)
        if (h[i] <= cut) low += f[i], ++n;
      if (n > 0 && low / n < all) fwd = -fwd;
    }
    const double height = h.maxCoeff() - h.minCoeff(), length = (S * fwd).maxCoeff() - (S * fwd).minCoeff();
    int limbs = 0;
    for (const Branch& b : branches) limbs += detail::limb_like(tree, b);
    if (!tmpl) {
      if (biped || (height > length && limbs >= 2))
        tmpl = SkeletonTemplate::Biped;
      else if (limbs >= 4)
        tmpl = SkeletonTemplate::Quadruped;
    }
    char hind[64];
    std::snprintf(hind, sizeof hind, "%.2f", hind_down);
    const std::string why = biped
                                ? "no quadruped body plan: it stands on its hind legs (the hips " + std::string(hind) +
                                      " hind leg lengths above the feet; the front limbs are off the ground): a biped"
                                : "no quadruped body plan found: " + trials[0].why + " (" + std::to_string(limbs) +
                                      " limb-like terminal branches on the curve skeleton)";
    if (!tmpl)
      throw NoBodyPlan("automatic skeleton: no body plan found: " + trials[0].why + " (" + std::to_string(limbs) +
                       " limb-like terminal branches on a curve skeleton of " + std::to_string(tree.node_count()) +
                       " nodes); choose a template");
    TemplateFitOptions fo;
    fo.up = up;
    fo.forward = fwd;
    res.skeleton = fit_skeleton_template(mesh, *tmpl, fo, &caster);
    res.forward = fwd;
    res.legs = limbs;
    res.message = why + "; fitted the " + std::string(skeleton_template_name(*tmpl)) + " template" + up_note;
  }
  res.stats.joints_ms = ms_since(t);
  res.stats.total_ms = ms_since(t0);
  report_progress(progress, 1.0, "automatic skeleton done");
  return res;
}

}  // namespace

}  // namespace zoo
