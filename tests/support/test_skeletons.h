#pragma once
// Skeletons the tests and benchmarks build themselves.
#include <string>
#include <vector>

#include "zoo/skeleton.h"

namespace zoo::test {

/// Builds a skeleton joint by joint, parents named (each parent added before its children).
struct SkeletonBuilder {
  std::vector<Joint> joints;
  /// Adds `name` at `p` under the joint named `parent` ("" for the root).
  void add(const std::string& name, const Vec3& p, const std::string& parent) {
    int pi = -1;
    for (size_t k = 0; k < joints.size(); ++k)
      if (joints[k].name == parent) pi = static_cast<int>(k);
    joints.push_back({name, p, pi});
  }
  Skeleton build() const { return Skeleton(joints); }
};

/// A quadruped in Z-up metres: pelvis at (0,0,1), spine along +X to the chest, neck and head, a 3-bone tail
/// towards −X, four 4-joint legs (hip/shoulder, thigh/upperarm, shin/forearm, foot/hand) down to z = 0;
/// ".L" legs at +Y. 29 joints, 28 bones: the size of the original's bear skeleton.
inline Skeleton quadruped() {
  SkeletonBuilder b;
  auto add = [&](const std::string& name, Vec3 p, const std::string& parent) { b.add(name, p, parent); };
  add("pelvis", {0, 0, 1}, "");
  add("spine.1", {0.4, 0, 1.05}, "pelvis");
  add("spine.2", {0.8, 0, 1.1}, "spine.1");
  add("chest", {1.2, 0, 1.1}, "spine.2");
  add("neck", {1.5, 0, 1.35}, "chest");
  add("head", {1.8, 0, 1.5}, "neck");
  add("snout", {2.1, 0, 1.4}, "head");
  add("tail.1", {-0.3, 0, 1.05}, "pelvis");
  add("tail.2", {-0.6, 0, 0.95}, "tail.1");
  add("tail.3", {-0.9, 0, 0.8}, "tail.2");
  for (const char* side : {"L", "R"}) {
    const double y = side[0] == 'L' ? 0.3 : -0.3;
    const std::string s = std::string(".") + side;
    add("hip" + s, {0, y, 0.9}, "pelvis");
    add("thigh" + s, {0, y, 0.55}, "hip" + s);
    add("shin" + s, {0.02, y, 0.2}, "thigh" + s);
    add("foot" + s, {0.1, y, 0}, "shin" + s);
    add("shoulder" + s, {1.2, y, 0.9}, "chest");
    add("upperarm" + s, {1.2, y, 0.55}, "shoulder" + s);
    add("forearm" + s, {1.22, y, 0.2}, "upperarm" + s);
    add("hand" + s, {1.3, y, 0}, "forearm" + s);
  }
  return b.build();
}

/// A smaller quadruped in Z-up, X forward (head at +X), Y = the animal's left: pelvis (root), spine x3, neck,
/// head, tail x2, four legs of three bones each hanging from the pelvis and spine.3. 20 joints, 19 bones.
inline Skeleton compact_quadruped() {
  SkeletonBuilder b;
  auto add = [&](const std::string& name, Vec3 p, const std::string& parent) { b.add(name, p, parent); };
  add("pelvis", {0, 0, 1}, "");
  add("spine.1", {0.3, 0, 1.02}, "pelvis");
  add("spine.2", {0.6, 0, 1.05}, "spine.1");
  add("spine.3", {0.9, 0, 1.05}, "spine.2");
  add("neck", {1.1, 0, 1.25}, "spine.3");
  add("head", {1.3, 0, 1.35}, "neck");
  add("tail.1", {-0.3, 0, 0.95}, "pelvis");
  add("tail.2", {-0.55, 0, 0.8}, "tail.1");
  for (const char* side : {"L", "R"}) {
    const double y = side[0] == 'L' ? 0.15 : -0.15;
    const std::string s = std::string(".") + side;
    add("shin" + s, {0.0, y, 0.55}, "pelvis");
    add("foot" + s, {-0.05, y, 0.15}, "shin" + s);
    add("toe" + s, {0.05, y, 0.0}, "foot" + s);
    add("forearm" + s, {0.9, y, 0.6}, "spine.3");
    add("hand" + s, {0.9, y, 0.15}, "forearm" + s);
    add("finger" + s, {1.0, y, 0.0}, "hand" + s);
  }
  return b.build();
}

}  // namespace zoo::test
