#pragma once
// Meshes shared by the benchmarks: the zoo animals (examples/zoo/meshes, extracted by setup) and a
// ~55k-vertex bear (the zoo bear after one Loop subdivision step), each loaded once per process.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

#include <map>
#include <string>

#include "support/zoo_meshes.h"
#include "zoo/mesh.h"
#include "zoo/mesh_io.h"

namespace zoo::bench {

inline const Mesh& zoo_mesh(const std::string& name) {
  static std::map<std::string, Mesh> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, read_mesh(test::zoo_mesh(name))).first;
  return it->second;
}

/// One Loop subdivision step (OpenMesh). Faces OpenMesh cannot take (non-manifold) are left out.
inline Mesh loop_subdivide(const Mesh& m) {
  using OM = OpenMesh::TriMesh_ArrayKernelT<>;
  OM om;
  std::vector<OM::VertexHandle> vh;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) vh.push_back(om.add_vertex(OM::Point(m.V(i, 0), m.V(i, 1), m.V(i, 2))));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) om.add_face(vh[m.F(f, 0)], vh[m.F(f, 1)], vh[m.F(f, 2)]);
  OpenMesh::Subdivider::Uniform::LoopT<OM> loop;
  loop.attach(om);
  loop(1);
  loop.detach();
  om.garbage_collection();
  Mesh out;
  out.V.resize(static_cast<Eigen::Index>(om.n_vertices()), 3);
  for (auto v : om.vertices()) {
    const auto p = om.point(v);
    out.V.row(v.idx()) << p[0], p[1], p[2];
  }
  out.F.resize(static_cast<Eigen::Index>(om.n_faces()), 3);
  for (auto f : om.faces()) {
    int k = 0;
    for (auto v : om.fv_range(f)) out.F(f.idx(), k++) = v.idx();
  }
  return out;
}

/// The zoo bear subdivided once: 13,826 → ~55k vertices, the size of the original's 49,998-vertex bear.
inline const Mesh& bear_50k() {
  static const Mesh m = loop_subdivide(zoo_mesh("bear"));
  return m;
}

}  // namespace zoo::bench
