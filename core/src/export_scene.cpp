#include "zoo/export_scene.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "zoo/error.h"
#include "zoo/export_range.h"

namespace zoo {

namespace {
void check_rigid(const Eigen::Isometry3d& T, const std::string& what) {
  if (!T.matrix().allFinite()) throw InvalidInput(what + " has a non-finite entry");
  const Eigen::Matrix3d R = T.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0)
    throw InvalidInput(what + " is not a rotation plus translation");
}

}  // namespace

void validate_export_scene(const ExportScene& s) {
  validate_mesh(Mesh{s.V, s.F}, "export mesh '" + s.name + "'");
  check_export_range(s.V, s.metres_per_unit, "export mesh '" + s.name + "'");
  const Eigen::Index n = s.V.rows();
  if (s.N.rows() != 0 && (s.N.rows() != n || !s.N.allFinite()))
    throw InvalidInput("export mesh '" + s.name + "': normals missing, wrong count or non-finite");
  if (s.bones.empty()) throw InvalidInput("export scene: has no bones");
  std::set<std::string> names;
  for (int b = 0; b < s.bone_count(); ++b) {
    const ExportBone& B = s.bones[b];
    if (B.name.empty() || !names.insert(B.name).second)
      throw InvalidInput("export scene: bone " + std::to_string(b) + " has an empty or duplicate name '" + B.name +
                         "'");
    if (B.parent < -1 || B.parent >= s.bone_count() || B.parent == b)
      throw InvalidInput("export scene: bone '" + B.name + "' has an invalid parent " + std::to_string(B.parent));
    check_rigid(B.bind_global, "export scene: bind pose of bone '" + B.name + "'");
    check_export_range(B.bind_global.translation().transpose(), s.metres_per_unit,
                       "export scene: bind pose of bone '" + B.name + "'");
    int steps = 0;  // walking up must reach a root within bone_count steps
    for (int p = B.parent; p >= 0; p = s.bones[p].parent)
      if (++steps > s.bone_count()) throw InvalidInput("export scene: bone '" + B.name + "' is on a parent cycle");
  }
  if (s.influence_bone.rows() != n || s.influence_weight.rows() != n ||
      s.influence_bone.cols() != s.influence_weight.cols() || s.influence_bone.cols() < 1 ||
      s.influence_bone.cols() > 8)
    throw InvalidInput("export scene: skin weights must be #V by K with 1 <= K <= 8");
  for (Eigen::Index v = 0; v < n; ++v) {
    double sum = 0;
    for (Eigen::Index k = 0; k < s.influence_weight.cols(); ++k) {
      const double w = s.influence_weight(v, k);
      const int b = s.influence_bone(v, k);
      if (!std::isfinite(w) || w < 0)
        throw InvalidInput("export scene: vertex " + std::to_string(v) + " has a negative or non-finite weight");
      if (b < 0 || b >= s.bone_count())
        throw InvalidInput("export scene: vertex " + std::to_string(v) + " names bone " + std::to_string(b) +
                           ", which does not exist");
      sum += w;
    }
    if (std::abs(sum - 1.0) > 1e-6)
      throw InvalidInput("export scene: weights of vertex " + std::to_string(v) + " sum to " + std::to_string(sum));
  }
  if (!(s.fps > 0) || !std::isfinite(s.fps)) throw InvalidInput("export scene: fps must be positive");
  if (s.frames.empty()) throw InvalidInput("export scene: the clip has no frames");
  for (int k = 0; k < s.frame_count(); ++k) {
    if (static_cast<int>(s.frames[k].size()) != s.bone_count())
      throw InvalidInput("export scene: frame " + std::to_string(s.first_frame + k) + " has " +
                         std::to_string(s.frames[k].size()) + " bone transforms for " + std::to_string(s.bone_count()) +
                         " bones");
    for (int b = 0; b < s.bone_count(); ++b) {
      const std::string what =
          "export scene: frame " + std::to_string(s.first_frame + k) + ", bone '" + s.bones[b].name + "'";
      check_rigid(s.frames[k][b], what);
      check_export_range(s.frames[k][b].translation().transpose(), s.metres_per_unit, what);
    }
  }
  if (!s.baked_vertices.empty()) {
    if (static_cast<int>(s.baked_vertices.size()) != s.frame_count())
      throw InvalidInput("export scene: baked vertices given for some frames only");
    for (int k = 0; k < s.frame_count(); ++k) {
      const Points& P = s.baked_vertices[static_cast<size_t>(k)];
      const std::string what = "export scene: baked frame " + std::to_string(s.first_frame + k);
      if (P.rows() != n || !P.allFinite()) throw InvalidInput(what + " is non-finite or has the wrong size");
      check_export_range(P, s.metres_per_unit, what);
    }
  }
}

Points skin_frame_lbs(const ExportScene& s, int frame_index) {
  if (frame_index < 0 || frame_index >= s.frame_count())
    throw InvalidInput("skin_frame_lbs: frame index " + std::to_string(frame_index) + " is outside 0.." +
                       std::to_string(s.frame_count() - 1));
  const std::vector<Eigen::Isometry3d>& pose = s.frames[static_cast<size_t>(frame_index)];
  if (static_cast<int>(pose.size()) != s.bone_count())
    throw InvalidInput("skin_frame_lbs: frame index " + std::to_string(frame_index) + " has " +
                       std::to_string(pose.size()) + " bone transforms for " + std::to_string(s.bone_count()) +
                       " bones");
  if (s.influence_bone.rows() != s.V.rows() || s.influence_weight.rows() != s.V.rows() ||
      s.influence_bone.cols() != s.influence_weight.cols() ||
      (s.influence_bone.size() > 0 &&
       (s.influence_bone.minCoeff() < 0 || s.influence_bone.maxCoeff() >= s.bone_count())))
    throw InvalidInput("skin_frame_lbs: skin weights do not match the mesh and bones");
  std::vector<Eigen::Matrix<double, 3, 4>> M(pose.size());
  for (size_t b = 0; b < pose.size(); ++b) M[b] = (pose[b] * s.bones[b].bind_global.inverse()).matrix().topRows<3>();
  const Eigen::Index n = s.V.rows(), K = s.influence_weight.cols();
  Points out(n, 3);
#pragma omp parallel for schedule(static)
  for (Eigen::Index v = 0; v < n; ++v) {
    const Eigen::Vector4d p(s.V(v, 0), s.V(v, 1), s.V(v, 2), 1.0);
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    for (Eigen::Index k = 0; k < K; ++k) {
      const double w = s.influence_weight(v, k);
      if (w != 0.0) q += w * (M[static_cast<size_t>(s.influence_bone(v, k))] * p);
    }
    out.row(v) = q.transpose();
  }
  return out;
}

Eigen::Isometry3d bone_local(const ExportScene& s, const std::vector<Eigen::Isometry3d>& global, int b) {
  const int parent = s.bones[static_cast<std::size_t>(b)].parent;
  if (parent < 0) return global[static_cast<std::size_t>(b)];
  return global[static_cast<std::size_t>(parent)].inverse() * global[static_cast<std::size_t>(b)];
}

std::string bone_tail_property(const Eigen::Vector3d& tail_in_file, const Eigen::Isometry3d& bind_in_file) {
  const Eigen::Vector3d t = bind_in_file.inverse() * tail_in_file;
  std::string out;
  for (int i = 0; i < 3; ++i) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, t[i]);
    if (i) out += ' ';
    out.append(buf, r.ptr);
  }
  return out;
}

int root_bone_count(const ExportScene& s) {
  int roots = 0;
  for (const ExportBone& b : s.bones) roots += b.parent < 0 ? 1 : 0;
  return roots;
}

std::string unique_armature_name(const ExportScene& s, const std::string& mesh_name) {
  std::set<std::string> used{mesh_name};
  for (const ExportBone& b : s.bones) used.insert(b.name);
  std::string name = "Armature";
  for (int i = 1; used.count(name); ++i) name = "Armature." + std::to_string(i);
  return name;
}

YUpMetres y_up_metres(const ExportScene& s) {
  YUpMetres c;
  c.scale = s.metres_per_unit;
  c.axes = rotation_to_y_up(s.up);
  return c;
}

}  // namespace zoo
