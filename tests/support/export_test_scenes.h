#pragma once
// Synthetic baked skinned animations for the exporter tests (FBX, glTF, mesh sequences), the interop checks
// (Blender, glTF-Validator) and the benchmarks: a tube along +Z (make_cylinder) with a chain of bones along its
// axis, weights blended linearly between neighbouring bone centres (or spread over several bones), and a clip
// that bends, twists and moves it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "zoo/export_scene.h"
#include "zoo/primitives.h"

namespace zoo::test {

struct TubeSceneOptions {
  int rings = 12;     ///< rings of the tube (rings + 1 vertex rings)
  int segments = 12;  ///< vertices per ring
  double radius = 0.2;
  double length = 3.0;
  int bones = 3;  ///< chain along the axis, bone i's head at z = i * length / bones
  int frames = 20;
  double fps = 24.0;
  int first_frame = 0;
  UpAxis up = UpAxis::Y;
  double metres_per_unit = 1.0;
  double bend_degrees = 50;  ///< peak local bend of each bone
  bool multi_root = false;   ///< declare the last chain bone a second root (its globals stay the same)
  bool unused_bone = false;  ///< add a leaf bone "unused" at the tip that no vertex uses
  bool rotated_rest =
      false;           ///< bone frames at rest rotated (Blender-like: local Y along the bone) instead of identity
  bool spin = false;   ///< the root also spins about the tube axis by 90° per frame (Euler unwrapping)
  int influences = 4;  ///< K columns of the skin (2 used, the rest padding with weight 0)
  /// > 2: each vertex is weighted to the `spread` bones nearest to it along the axis (smooth falloff, at most
  /// `influences`), e.g. 8 with influences = 8 for files that need a second JOINTS/WEIGHTS set.
  int spread = 0;
};

/// Fills bones, skin and clip of `s`, whose mesh (s.V) lies along +Z between z = 0 and z = length.
inline void rig_along_z(ExportScene& s, double length, const TubeSceneOptions& o) {
  const int nb = o.bones + (o.unused_bone ? 1 : 0);
  const double seg = length / o.bones;
  // Rest frame rotation of every bone (the rig's choice; the skin does not depend on it).
  Eigen::Matrix3d rest_rot = Eigen::Matrix3d::Identity();
  if (o.rotated_rest)
    rest_rot = Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix() *
               Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  s.bones.clear();
  for (int b = 0; b < nb; ++b) {
    ExportBone bone;
    bone.name = b < o.bones ? "bone" + std::to_string(b) : std::string("unused");
    bone.parent = b == 0 ? -1 : b - 1;
    if (o.multi_root && b == o.bones - 1 && b > 0) bone.parent = -1;
    bone.bind_global = Eigen::Isometry3d::Identity();
    bone.bind_global.translation() = Eigen::Vector3d(0, 0, b * seg);
    bone.bind_global.linear() = rest_rot;
    s.bones.push_back(bone);
  }
  // Weights: linear between the centres of neighbouring bones.
  const Eigen::Index n = s.V.rows();
  s.influence_bone.setZero(n, o.influences);
  s.influence_weight.setZero(n, o.influences);
  for (Eigen::Index v = 0; v < n; ++v) {
    const double u = std::clamp(s.V(v, 2) / seg - 0.5, 0.0, o.bones - 1.0);
    const int b0 = std::min(static_cast<int>(std::floor(u)), o.bones - 1);
    const int b1 = std::min(b0 + 1, o.bones - 1);
    const double t = u - b0;
    if (o.spread > 2) {
      // The `spread` bones whose centres (u = b) are nearest, weights falling off smoothly with the distance.
      const int m = std::min({o.spread, o.influences, o.bones});
      std::vector<std::pair<double, int>> near;
      for (int b = 0; b < o.bones; ++b) near.emplace_back(std::abs(u - b), b);
      std::sort(near.begin(), near.end());
      double sum = 0;
      for (int k = 0; k < m; ++k) sum += std::exp(-near[k].first * near[k].first / 2.0);
      for (int k = 0; k < m; ++k) {
        s.influence_bone(v, k) = near[k].second;
        s.influence_weight(v, k) = std::exp(-near[k].first * near[k].first / 2.0) / sum;
      }
      continue;
    }
    s.influence_bone(v, 0) = b0;
    s.influence_weight(v, 0) = b1 == b0 ? 1.0 : 1.0 - t;
    if (o.influences > 1 && b1 != b0) {
      s.influence_bone(v, 1) = b1;
      s.influence_weight(v, 1) = t;
    }
  }
  // Clip: each bone bends about its local X and Y, twists a little, the root moves.
  const double deg = std::numbers::pi / 180;
  s.frames.clear();
  for (int k = 0; k < o.frames; ++k) {
    const double ph = 2 * std::numbers::pi * k / std::max(1, o.frames - 1);
    std::vector<Eigen::Isometry3d> pose(nb);  // bone frames without the rest rotation
    for (int b = 0; b < nb; ++b) {
      Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
      local.translation() =
          b == 0 ? Eigen::Vector3d(0.1 * length * std::sin(ph), 0.03 * length * k / std::max(1, o.frames),
                                   0.07 * length * std::cos(ph))
                 : Eigen::Vector3d(0, 0, seg);
      const double a = o.bend_degrees * deg * std::sin(ph + 0.7 * b);
      local.linear() =
          (Eigen::AngleAxisd(b == 0 && o.spin ? 90 * deg * k : 0.25 * a, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(0.5 * a, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
      pose[b] = b == 0 ? local : pose[b - 1] * local;
    }
    std::vector<Eigen::Isometry3d> frame(nb);
    for (int b = 0; b < nb; ++b) {
      frame[b] = pose[b];
      frame[b].linear() = pose[b].linear() * rest_rot;
    }
    s.frames.push_back(frame);
  }
}

inline ExportScene make_tube_scene(const TubeSceneOptions& o) {
  ExportScene s;
  s.name = "tube";
  s.up = o.up;
  s.metres_per_unit = o.metres_per_unit;
  s.fps = o.fps;
  s.first_frame = o.first_frame;
  const Mesh m = make_cylinder(o.radius, o.length, o.rings, o.segments);
  s.V = m.V;
  s.F = m.F;
  rig_along_z(s, o.length, o);
  return s;
}

/// Any mesh (e.g. a zoo animal) with the tube's rig laid along the longest side of its bounding box
/// (o.length, radius, rings and segments are ignored).
inline ExportScene make_mesh_rig_scene(const Mesh& mesh, const std::string& name, const TubeSceneOptions& o) {
  ExportScene s;
  s.name = name;
  s.up = o.up;
  s.metres_per_unit = o.metres_per_unit;
  s.fps = o.fps;
  s.first_frame = o.first_frame;
  s.F = mesh.F;
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff().transpose(), hi = mesh.V.colwise().maxCoeff().transpose();
  int a = 0;
  (hi - lo).maxCoeff(&a);
  // A: axis space (rig along +Z from 0) -> mesh space (rig along axis a from its minimum, through the centre).
  Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R.col(2) = Eigen::Vector3d::Unit(a);
  R.col(0) = Eigen::Vector3d::Unit((a + 1) % 3);
  R.col(1) = Eigen::Vector3d::Unit((a + 2) % 3);
  A.linear() = R;
  A.translation() = 0.5 * (lo + hi);
  A.translation()[a] = lo[a];
  s.V = (A.inverse() * mesh.V.transpose()).transpose();
  rig_along_z(s, hi[a] - lo[a], o);
  s.V = mesh.V;
  for (ExportBone& b : s.bones) b.bind_global = A * b.bind_global;
  for (auto& f : s.frames)
    for (auto& T : f) T = A * T;
  return s;
}

/// A malformed scene and a piece of the message an exporter must refuse it with.
struct MalformedScene {
  std::string needle;
  ExportScene scene;
};

/// The faults every exporter refuses (validate_export_scene), each made from `good` (a tube scene with at
/// least 4 frames and 3 bones): a NaN position, no vertices, a frame missing a bone, a non-finite pose, no
/// frames, a zero unit scale, weights that do not sum to one.
inline std::vector<MalformedScene> malformed_scenes(const ExportScene& good) {
  std::vector<MalformedScene> out;
  auto add = [&](std::string needle, auto&& spoil) {
    ExportScene bad = good;
    spoil(bad);
    out.push_back({std::move(needle), std::move(bad)});
  };
  add("non-finite", [](ExportScene& s) { s.V(5, 1) = std::nan(""); });
  add("no vertices", [](ExportScene& s) {
    s.V.resize(0, 3);
    s.F.resize(0, 3);
    s.influence_bone.resize(0, 4);
    s.influence_weight.resize(0, 4);
  });
  add("frame 3 has 2 bone transforms for 3 bones", [](ExportScene& s) { s.frames[3].pop_back(); });
  add("frame 2, bone 'bone1'",
      [](ExportScene& s) { s.frames[2][1].translation().x() = std::numeric_limits<double>::infinity(); });
  add("no frames", [](ExportScene& s) { s.frames.clear(); });
  add("metres_per_unit", [](ExportScene& s) { s.metres_per_unit = 0; });
  add("vertex 0", [](ExportScene& s) { s.influence_weight(0, 0) = 0.5; });
  return out;
}

}  // namespace zoo::test
