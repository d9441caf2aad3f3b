#pragma once
// CPU side of the viewport's live surface upload: float positions and smooth vertex normals, recomputed
// every frame of a drag for the whole surface (~50k vertices). The topology (a vertex → incident faces
// table) is built once per mesh, so update() allocates nothing and runs in parallel (OpenMP) without
// write conflicts: each vertex sums its own faces' normals.
#include <vector>

#include "zoo/mesh.h"

namespace zoo::ui {

class SurfaceBuffers {
 public:
  /// Once per mesh: stores #F by 3 triangles over `vertex_count` vertices and builds the adjacency.
  void set_topology(const Triangles& F, int vertex_count);
  /// Every frame: fills positions() and normals() from #V by 3 positions `V` (#V must equal vertex_count).
  /// Normals are area-weighted and unit; a vertex with no (non-degenerate) face gets `fallback`. Non-finite
  /// input coordinates are written as 0 (no NaN reaches the GPU).
  void update(const Points& V, const Vec3& fallback_normal = Vec3::UnitY());

  int vertex_count() const { return vertex_count_; }
  int face_count() const { return static_cast<int>(indices_.size() / 3); }
  /// 3·#V floats: x y z per vertex.
  const std::vector<float>& positions() const { return positions_; }
  /// 3·#V floats: unit normal per vertex.
  const std::vector<float>& normals() const { return normals_; }
  /// 3·#F unsigned indices (for the element buffer).
  const std::vector<unsigned>& indices() const { return indices_; }

 private:
  int vertex_count_ = 0;
  std::vector<unsigned> indices_;
  std::vector<int> vf_offsets_;      // #V + 1
  std::vector<int> vf_faces_;        // 3·#F
  std::vector<float> face_normals_;  // 3·#F
  std::vector<float> positions_, normals_;
};

}  // namespace zoo::ui
