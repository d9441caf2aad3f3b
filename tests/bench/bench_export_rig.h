#pragma once
// The scene the exporter benchmarks write (issue 5 / 6 targets: 120 frames of a ~50k-vertex, ~28-bone rig in
// <= 1 s): a 50 050-vertex, 100 096-triangle tube with a 28-bone chain and a 120-frame clip, built once per process.
#include "support/export_test_scenes.h"

namespace zoo::bench {

inline const ExportScene& big_export_rig() {
  static const ExportScene s = [] {
    zoo::test::TubeSceneOptions o;
    o.rings = 390;  // 391 rings x 128 + 2 caps = 50 050 vertices, 100 096 triangles
    o.segments = 128;
    o.length = 10;
    o.radius = 0.5;
    o.bones = 28;
    o.frames = 120;
    o.bend_degrees = 20;
    o.rotated_rest = true;
    return zoo::test::make_tube_scene(o);
  }();
  return s;
}

}  // namespace zoo::bench
