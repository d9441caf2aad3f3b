// Skeleton templates fitted to a mesh (skeleton_template.h).
#include "zoo/skeleton_template.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "zoo/error.h"
#include "zoo/volume_snap.h"

namespace zoo {
namespace {

struct TemplateJoint {
  const char* name;
  const char* parent;  // "" for the root
  double f, u, l;      // body coordinates (see the header); .R joints are mirrored from .L ones
};

// Hind and front legs of the quadruped (the .L side; .R mirrors l).
const TemplateJoint kQuadrupedCore[] = {
    {"pelvis", "", -0.32, 0.63, 0},
    {"spine.001", "pelvis", -0.12, 0.61, 0},
    {"spine.002", "spine.001", 0.05, 0.64, 0},
    {"chest", "spine.002", 0.17, 0.64, 0},
    {"neck", "chest", 0.33, 0.80, 0},
    {"head", "neck", 0.42, 0.77, 0},
    {"snout", "head", 0.47, 0.75, 0},
    {"pelvis.L", "pelvis", -0.32, 0.57, 0.21},
    {"thigh.L", "pelvis.L", -0.335, 0.37, 0.24},
    {"shin.L", "thigh.L", -0.375, 0.21, 0.27},
    {"foot.L", "shin.L", -0.37, 0.08, 0.29},
    {"toe.L", "foot.L", -0.35, 0.03, 0.31},
    {"shoulder.L", "chest", 0.13, 0.57, 0.21},
    {"upperarm.L", "shoulder.L", 0.095, 0.37, 0.24},
    {"forearm.L", "upperarm.L", 0.10, 0.21, 0.23},
    {"hand.L", "forearm.L", 0.115, 0.08, 0.25},
    {"finger.L", "hand.L", 0.13, 0.03, 0.28},
};
const TemplateJoint kQuadrupedTail[] = {
    {"tail.001", "pelvis", -0.41, 0.80, 0},
    {"tail.002", "tail.001", -0.44, 0.65, 0},
    {"tail.003", "tail.002", -0.45, 0.45, 0},
    {"tail.004", "tail.003", -0.47, 0.30, 0},
};
const TemplateJoint kBiped[] = {
    {"pelvis", "", 0, 0.53, 0},
    {"spine.001", "pelvis", 0, 0.61, 0},
    {"chest", "spine.001", 0, 0.71, 0},
    {"neck", "chest", 0, 0.83, 0},
    {"head", "neck", 0, 0.90, 0},
    {"head.top", "head", 0, 0.97, 0},
    {"pelvis.L", "pelvis", 0, 0.50, 0.08},
    {"thigh.L", "pelvis.L", 0, 0.28, 0.09},
    {"shin.L", "thigh.L", 0, 0.05, 0.10},
    {"foot.L", "shin.L", 0.25, 0.02, 0.10},
    {"shoulder.L", "chest", 0, 0.80, 0.12},
    {"upperarm.L", "shoulder.L", 0, 0.68, 0.25},
    {"forearm.L", "upperarm.L", 0, 0.56, 0.36},
    {"hand.L", "forearm.L", 0, 0.50, 0.42},
};
const TemplateJoint kBird[] = {
    {"pelvis", "", -0.10, 0.45, 0},
    {"spine.001", "pelvis", 0.05, 0.50, 0},
    {"chest", "spine.001", 0.15, 0.55, 0},
    {"neck", "chest", 0.25, 0.70, 0},
    {"head", "neck", 0.32, 0.85, 0},
    {"beak", "head", 0.45, 0.85, 0},
    {"tail.001", "pelvis", -0.30, 0.45, 0},
    {"tail.002", "tail.001", -0.45, 0.42, 0},
    {"shoulder.L", "chest", 0.12, 0.60, 0.08},
    {"upperarm.L", "shoulder.L", 0.05, 0.62, 0.20},
    {"forearm.L", "upperarm.L", -0.05, 0.62, 0.33},
    {"hand.L", "forearm.L", -0.15, 0.60, 0.46},
    {"pelvis.L", "pelvis", -0.05, 0.40, 0.07},
    {"thigh.L", "pelvis.L", 0.0, 0.25, 0.08},
    {"shin.L", "thigh.L", -0.02, 0.08, 0.08},
    {"foot.L", "shin.L", 0.08, 0.01, 0.08},
};

std::string mirrored(const std::string& name) {
  if (name.size() > 2 && name.compare(name.size() - 2, 2, ".L") == 0) return name.substr(0, name.size() - 2) + ".R";
  return name;
}

struct Row {
  std::string name, parent;
  double f, u, l;
};

std::vector<Row> template_rows(SkeletonTemplate t, int chain_joints) {
  std::vector<Row> rows;
  auto add = [&](const TemplateJoint* b, const TemplateJoint* e) {
    for (const TemplateJoint* j = b; j != e; ++j) rows.push_back({j->name, j->parent, j->f, j->u, j->l});
  };
  switch (t) {
    case SkeletonTemplate::Quadruped:
      add(std::begin(kQuadrupedCore), std::end(kQuadrupedCore));
      add(std::begin(kQuadrupedTail), std::end(kQuadrupedTail));
      break;
    case SkeletonTemplate::QuadrupedNoTail: add(std::begin(kQuadrupedCore), std::end(kQuadrupedCore)); break;
    case SkeletonTemplate::Biped: add(std::begin(kBiped), std::end(kBiped)); break;
    case SkeletonTemplate::Bird: add(std::begin(kBird), std::end(kBird)); break;
    case SkeletonTemplate::Chain:
      for (int i = 0; i < chain_joints; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "spine.%03d", i + 1);
        const double f = -0.45 + 0.9 * i / (chain_joints - 1);
        rows.push_back({i + 1 == chain_joints ? std::string("head") : std::string(name), i == 0 ? "" : rows.back().name,
                        f, 0.5, 0});
      }
      return rows;
  }
  const size_t n = rows.size();
  for (size_t i = 0; i < n; ++i)
    if (rows[i].l != 0)
      rows.push_back({mirrored(rows[i].name), mirrored(rows[i].parent), rows[i].f, rows[i].u, -rows[i].l});
  return rows;
}

}  // namespace

const char* skeleton_template_name(SkeletonTemplate t) {
  switch (t) {
    case SkeletonTemplate::Quadruped: return "quadruped";
    case SkeletonTemplate::QuadrupedNoTail: return "quadruped-no-tail";
    case SkeletonTemplate::Biped: return "biped";
    case SkeletonTemplate::Bird: return "bird";
    case SkeletonTemplate::Chain: return "chain";
  }
  return "?";
}

std::optional<SkeletonTemplate> parse_skeleton_template(std::string_view name) {
  for (SkeletonTemplate t : {SkeletonTemplate::Quadruped, SkeletonTemplate::QuadrupedNoTail, SkeletonTemplate::Biped,
                             SkeletonTemplate::Bird, SkeletonTemplate::Chain})
    if (name == skeleton_template_name(t)) return t;
  if (name == "snake" || name == "tail") return SkeletonTemplate::Chain;
  return std::nullopt;
}

Skeleton fit_skeleton_template(const Mesh& mesh, SkeletonTemplate t, const TemplateFitOptions& options,
                               const MeshRayCaster* caster) {
  validate_mesh(mesh, "template fit mesh");
  if (!(options.up.norm() > 0) || !options.up.allFinite())
    throw InvalidInput("template fit: up must be a non-zero vector");
  if (!(options.forward.norm() > 0) || !options.forward.allFinite())
    throw InvalidInput("template fit: forward must be a non-zero vector");
  if (options.chain_joints < 2 || options.chain_joints > 64)
    throw InvalidInput("template fit: chain_joints must be in 2..64, got " + std::to_string(options.chain_joints));
  const Vec3 up = options.up.normalized();
  Vec3 fwd = options.forward - options.forward.dot(up) * up;
  if (fwd.norm() < 1e-6 * options.forward.norm()) throw InvalidInput("template fit: forward is parallel to up");
  fwd.normalize();
  const Vec3 left = up.cross(fwd);

  // The mesh's extent in the body frame.
  Eigen::Matrix3d frame;
  frame.col(0) = fwd, frame.col(1) = up, frame.col(2) = left;
  const Points B = mesh.V * frame;
  const Vec3 lo = B.colwise().minCoeff().transpose(), hi = B.colwise().maxCoeff().transpose();
  const Vec3 size = hi - lo, mid = 0.5 * (lo + hi);

  const std::vector<Row> rows = template_rows(t, options.chain_joints);
  std::vector<Joint> joints;
  for (const Row& r : rows) {
    const Vec3 body(mid.x() + r.f * size.x(), lo.y() + r.u * size.y(), mid.z() + r.l * size.z());
    joints.push_back({r.name, frame * body, -1});
  }
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t k = 0; k < rows.size(); ++k)
      if (rows[k].name == rows[i].parent) joints[i].parent = static_cast<int>(k);

  if (options.snap) {
    std::unique_ptr<MeshRayCaster> own;
    if (!caster) own = std::make_unique<MeshRayCaster>(mesh), caster = own.get();
    // Each joint's limb direction: towards its first child, or from its parent for a leaf.
    std::vector<Vec3> axis(joints.size(), fwd);
    for (size_t i = 0; i < joints.size(); ++i) {
      int child = -1;
      for (size_t k = 0; k < joints.size(); ++k)
        if (joints[k].parent == static_cast<int>(i)) {
          child = static_cast<int>(k);
          break;
        }
      Vec3 d = Vec3::Zero();
      if (child >= 0)
        d = joints[static_cast<size_t>(child)].position - joints[i].position;
      else if (joints[i].parent >= 0)
        d = joints[i].position - joints[static_cast<size_t>(joints[i].parent)].position;
      if (d.norm() > 0) axis[i] = d.normalized();
    }
    // A side joint stays on its side: centring a girdle joint (pelvis.L, a few hundredths of the width off
    // the midline) in the cross-section perpendicular to its bone would carry it to the torso's middle and
    // across, so its move is bounded by its distance to the midline plane; one still outside then goes into
    // the volume outwards (away from the midline) or straight up or down, and only failing those is it snapped
    // without a bound.
    const std::vector<Joint> table = joints;
    for (size_t i = 0; i < joints.size(); ++i) {
      const double off_midline = std::abs((table[i].position - frame * mid).dot(left));
      const double max_move = rows[i].l != 0 ? 0.9 * off_midline : std::numeric_limits<double>::infinity();
      joints[i].position = snap_inside(*caster, table[i].position, axis[i], max_move, up);
      if (rows[i].l != 0 && !inside_volume(*caster, joints[i].position)) {
        // Still outside (a bird's narrow legs under a wide body): into the volume outwards, or straight up or
        // down (which keeps its side), whichever ray enters first.
        const Vec3 outwards = rows[i].l > 0 ? left : Vec3(-left);
        for (const Vec3& d : {outwards, up, Vec3(-up)})
          if (const auto q = caster->volume_midpoint(table[i].position, d); q && inside_volume(*caster, *q)) {
            joints[i].position = *q;
            break;
          }
      }
      if (!inside_volume(*caster, joints[i].position))
        joints[i].position =
            snap_inside(*caster, table[i].position, axis[i], std::numeric_limits<double>::infinity(), up);
    }
  }
  return Skeleton(std::move(joints));
}

}  // namespace zoo
