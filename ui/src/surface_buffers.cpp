#include "zoo/ui/surface_buffers.h"

#include <cmath>

namespace zoo::ui {

namespace {
constexpr int kParallelVertices = 200000;
}

void SurfaceBuffers::set_topology(const Triangles& F, int vertex_count) {
  vertex_count_ = vertex_count;
  const int nf = static_cast<int>(F.rows());
  indices_.resize(3 * static_cast<size_t>(nf));
  vf_offsets_.assign(static_cast<size_t>(vertex_count) + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      indices_[3 * f + k] = static_cast<unsigned>(v);
      if (v >= 0 && v < vertex_count) ++vf_offsets_[v + 1];
    }
  for (int v = 0; v < vertex_count; ++v) vf_offsets_[v + 1] += vf_offsets_[v];
  vf_faces_.resize(static_cast<size_t>(vf_offsets_[vertex_count]));
  std::vector<int> fill(vf_offsets_.begin(), vf_offsets_.end() - 1);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      if (v >= 0 && v < vertex_count) vf_faces_[fill[v]++] = f;
    }
  face_normals_.assign(3 * static_cast<size_t>(nf), 0.f);
  positions_.assign(3 * static_cast<size_t>(vertex_count), 0.f);
  normals_.assign(3 * static_cast<size_t>(vertex_count), 0.f);
}

void SurfaceBuffers::update(const Points& V, const Vec3& fallback_normal) {
  if (V.rows() != vertex_count_) return;
  const int nv = vertex_count_, nf = face_count();
  const double* P = V.data();
  float* pos = positions_.data();
  float* fn = face_normals_.data();
  float* nrm = normals_.data();
  const unsigned* idx = indices_.data();

  // Two passes and one barrier: face normals straight from the double positions, then per vertex the
  // float position and the sum of its faces' normals (each vertex writes only its own entries).
  // Threads only for big surfaces: at 50k vertices one core takes ~0.7 ms, and on a loaded 2-core machine
  // (the ARAP solver's own threads, a build) the OpenMP barrier costs more than it saves (measured 9.8 ms
  // wall with 2 threads against 1.4 ms with one; tests/ui/bench_ui.cpp).
#pragma omp parallel if (nv > kParallelVertices)
  {
#pragma omp for schedule(static)
    for (int f = 0; f < nf; ++f) {
      const double* a = P + 3 * idx[3 * f];
      const double* b = P + 3 * idx[3 * f + 1];
      const double* c = P + 3 * idx[3 * f + 2];
      const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      // |cross| = 2·area: area weighting for free
      fn[3 * f] = static_cast<float>(e1[1] * e2[2] - e1[2] * e2[1]);
      fn[3 * f + 1] = static_cast<float>(e1[2] * e2[0] - e1[0] * e2[2]);
      fn[3 * f + 2] = static_cast<float>(e1[0] * e2[1] - e1[1] * e2[0]);
    }
#pragma omp for schedule(static)
    for (int v = 0; v < nv; ++v) {
      for (int k = 0; k < 3; ++k) {
        const double x = P[3 * v + k];
        pos[3 * v + k] = std::isfinite(x) ? static_cast<float>(x) : 0.f;
      }
      float n[3] = {0.f, 0.f, 0.f};
      for (int i = vf_offsets_[v]; i < vf_offsets_[v + 1]; ++i) {
        const float* m = fn + 3 * vf_faces_[i];
        n[0] += m[0];
        n[1] += m[1];
        n[2] += m[2];
      }
      const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len > 1e-30f && std::isfinite(len)) {
        nrm[3 * v] = n[0] / len;
        nrm[3 * v + 1] = n[1] / len;
        nrm[3 * v + 2] = n[2] / len;
      } else {
        nrm[3 * v] = static_cast<float>(fallback_normal.x());
        nrm[3 * v + 1] = static_cast<float>(fallback_normal.y());
        nrm[3 * v + 2] = static_cast<float>(fallback_normal.z());
      }
    }
  }
}

}  // namespace zoo::ui
