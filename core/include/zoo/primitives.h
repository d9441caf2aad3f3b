#pragma once
// Small meshes the project generates itself, for tests and benchmarks.
#include "zoo/mesh.h"

namespace zoo {

/// Closed axis-aligned box centred at the origin, each face split into n by n quads (2 triangles each).
Mesh make_box(const Vec3& size, int n = 1);

/// Closed cylinder along +Z from z = 0 to z = length: `rings` + 1 rings of `segments` vertices each,
/// plus one centre vertex per cap. Vertex order: ring by ring from z = 0, then the two cap centres.
Mesh make_cylinder(double radius, double length, int rings, int segments);

/// Closed UV sphere of the given radius centred at the origin.
Mesh make_sphere(double radius, int stacks, int slices);

}  // namespace zoo
