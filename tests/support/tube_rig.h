#pragma once
// The kinked tube the animation and export tests rig: a cylinder along +Z (radius 0.25, 0..3) with a 3-bone
// chain whose joints (root, a, b, tip) leave the axis a little, and the clip they animate it with.
#include "zoo/animation_clip.h"
#include "zoo/primitives.h"
#include "zoo/skeleton.h"

namespace zoo::test {

inline Mesh kinked_tube_mesh() { return make_cylinder(0.25, 3.0, 30, 16); }

inline Skeleton kinked_tube_skeleton() {
  return Skeleton(
      {{"root", Vec3(0, 0, 0), -1}, {"a", Vec3(0, 0, 1), 0}, {"b", Vec3(0.1, 0, 2), 1}, {"tip", Vec3(0, 0.1, 3), 2}});
}

/// 13 frames (0..12): the tip swings out and back, the root is held.
inline AnimationClip tube_clip() {
  AnimationClip c;
  c.fps = 24;
  c.first_frame = 0;
  c.last_frame = 12;
  AnimationTrack tip;
  tip.joint = "tip";
  tip.keys = {{0, Vec3(0, 0.1, 3), Interpolation::Smooth},
              {6, Vec3(0.8, 0.2, 2.8), Interpolation::Linear},
              {12, Vec3(0, 0.6, 2.9), Interpolation::Smooth}};
  AnimationTrack root;
  root.joint = "root";
  root.keys = {{0, Vec3(0, 0, 0), Interpolation::Constant}};
  c.tracks = {tip, root};
  return c;
}

}  // namespace zoo::test
