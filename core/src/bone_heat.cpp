#include "zoo/bone_heat.h"

#include <embree3/rtcore.h>
#include <omp.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "bone_heat_islands.h"
#include "embree_scene.h"
#include "zoo/cotangent.h"
#include "zoo/error.h"

namespace zoo {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr int kMaxTies = 8;             // bones sharing one vertex's heat at equal distance
constexpr double kTieTolerance = 1e-5;  // relative distance within which bones tie
constexpr double kSegmentEps = 1e-5;    // visibility segment shortened by this times the diagonal at both ends
constexpr double kMinDistance = 1e-4;   // d_i floor, times the diagonal
constexpr double kAreaFloor = 1e-10;    // vertex-area floor, times the mean vertex area

// Nearest bones of one vertex: either the nearest visible ones or the nearest by distance.
struct Nearest {
  double distance = 0;
  int count = 0;  // 0: none
  std::array<int, kMaxTies> bones{};
};

// ---- Embree visibility -------------------------------------------------------------------------------

struct VisContext {
  RTCIntersectContext ctx;  // must be first: Embree hands this pointer back to the filter
  int vertex = -1;
};

// Ignores hits on the triangles around the ray's own vertex (they contain the ray origin).
void occluded_filter(const RTCFilterFunctionNArguments* args) {
  const auto* vc = reinterpret_cast<const VisContext*>(args->context);
  const int* F = static_cast<const int*>(args->geometryUserPtr);
  for (unsigned k = 0; k < args->N; ++k) {
    if (args->valid[k] != -1) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, k);
    const int* f = F + 3 * static_cast<size_t>(prim);
    if (f[0] == vc->vertex || f[1] == vc->vertex || f[2] == vc->vertex) args->valid[k] = 0;
  }
}

class Occluder {
 public:
  // Builds a scene of the mesh triangles (embree_scene.h, shared with the ray caster) with the filter that
  // ignores a ray's own vertex. ok() is false if Embree fails.
  Occluder(const Points& V, const Triangles& F, const Vec3& origin)
      : scene_(V, F, origin,
               [&F](RTCGeometry g) {
                 rtcSetGeometryOccludedFilterFunction(g, occluded_filter);
                 rtcSetGeometryUserData(g, const_cast<int*>(F.data()));
               }),
        origin_(origin) {}
  bool ok() const { return scene_.ok(); }

  // True if the segment from mesh vertex `vertex` at `from` to `to` crosses no triangle (other than those
  // around the vertex). `eps` is trimmed off both ends.
  bool visible(int vertex, const Vec3& from, const Vec3& to, double eps) const {
    const Vec3 d = to - from;
    const double len = d.norm();
    if (!(len > 2 * eps)) return true;
    VisContext vc;
    rtcInitIntersectContext(&vc.ctx);
    vc.vertex = vertex;
    RTCRay ray;
    ray.org_x = static_cast<float>(from.x() - origin_.x());
    ray.org_y = static_cast<float>(from.y() - origin_.y());
    ray.org_z = static_cast<float>(from.z() - origin_.z());
    ray.dir_x = static_cast<float>(d.x());
    ray.dir_y = static_cast<float>(d.y());
    ray.dir_z = static_cast<float>(d.z());
    ray.tnear = static_cast<float>(eps / len);
    ray.tfar = static_cast<float>(1.0 - eps / len);
    ray.time = 0.f;
    ray.mask = 0xFFFFFFFFu;
    ray.id = 0;
    ray.flags = 0;
    rtcOccluded1(scene_.scene(), &vc.ctx, &ray);
    return ray.tfar >= 0.f;  // set to -inf when occluded
  }

 private:
  detail::EmbreeScene scene_;
  Vec3 origin_;
};

// ---- the factor, packed for multi-right-hand-side solves ------------------------------------------------

constexpr int kBlock = 4;  // right-hand sides per pass over the factor (one AVX2 register of doubles)

// SimplicialLDLT's P⁻¹ L D Lᵀ P in plain arrays. Solving for kBlock right-hand sides in one pass over L
// reads the factor once instead of kBlock times (4x faster than column-by-column solves on the 55k bear).
struct PackedLdlt {
  int n = 0;
  std::vector<int> Lp, Li;  // strictly lower part of the unit lower triangular L, compressed by column
  std::vector<double> Lx;
  std::vector<double> Dinv;  // 1 / D
  std::vector<int> perm;     // the fill-reducing permutation: row i of the system is row perm[i] of y

  // False if D has a non-positive or non-finite entry (the system is not positive definite).
  bool pack(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& ldlt) {
    const auto& L = ldlt.matrixL().nestedExpression();
    const Eigen::VectorXd D = ldlt.vectorD();
    n = static_cast<int>(L.cols());
    Dinv.resize(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
      if (!(D[j] > 0) || !std::isfinite(D[j])) return false;
      Dinv[j] = 1.0 / D[j];
    }
    Lp.assign(static_cast<size_t>(n) + 1, 0);
    Li.clear();
    Lx.clear();
    Li.reserve(static_cast<size_t>(L.nonZeros()));
    Lx.reserve(static_cast<size_t>(L.nonZeros()));
    for (int j = 0; j < n; ++j) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(L, j); it; ++it)
        if (it.row() > j) Li.push_back(static_cast<int>(it.row())), Lx.push_back(it.value());
      Lp[j + 1] = static_cast<int>(Li.size());
    }
    perm.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) perm[i] = ldlt.permutationP().indices()[i];
    return true;
  }

  // y: n by kBlock, row-major, in permuted order; overwritten with the solutions (still permuted).
  void solve(double* __restrict y) const {
    for (int j = 0; j < n; ++j) {  // L z = y
      const double* yj = y + kBlock * static_cast<size_t>(j);
      for (int p = Lp[j]; p < Lp[j + 1]; ++p) {
        double* yi = y + kBlock * static_cast<size_t>(Li[p]);
        const double l = Lx[p];
        for (int k = 0; k < kBlock; ++k) yi[k] -= l * yj[k];
      }
    }
    for (int j = 0; j < n; ++j)  // D
      for (int k = 0; k < kBlock; ++k) y[kBlock * static_cast<size_t>(j) + k] *= Dinv[j];
    for (int j = n - 1; j >= 0; --j) {  // Lᵀ x = z
      double acc[kBlock];
      for (int k = 0; k < kBlock; ++k) acc[k] = y[kBlock * static_cast<size_t>(j) + k];
      for (int p = Lp[j]; p < Lp[j + 1]; ++p) {
        const double* yi = y + kBlock * static_cast<size_t>(Li[p]);
        const double l = Lx[p];
        for (int k = 0; k < kBlock; ++k) acc[k] -= l * yi[k];
      }
      for (int k = 0; k < kBlock; ++k) y[kBlock * static_cast<size_t>(j) + k] = acc[k];
    }
  }
};

// ---- helpers -------------------------------------------------------------------------------------------

struct Segment {
  Vec3 a, e;    // parent joint, child joint
  Vec3 dir;     // e - a
  double len2;  // |e - a|²
};

Vec3 closest_point(const Segment& s, const Vec3& p) {
  if (!(s.len2 > 0)) return s.a;
  const double t = std::clamp((p - s.a).dot(s.dir) / s.len2, 0.0, 1.0);
  return s.a + t * s.dir;
}

// Connected components over triangles (union-find); returns the component id of each vertex, ids 0..n-1.
std::vector<int> components(int nv, const Triangles& F, int& count) {
  std::vector<int> parent(static_cast<size_t>(nv));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int a = find(F(f, 0)), b = find(F(f, 1)), c = find(F(f, 2));
    parent[b] = a;
    parent[c] = a;
  }
  std::vector<int> id(static_cast<size_t>(nv), -1), comp(static_cast<size_t>(nv));
  count = 0;
  for (int i = 0; i < nv; ++i) {
    const int r = find(i);
    if (id[r] < 0) id[r] = count++;
    comp[i] = id[r];
  }
  return comp;
}

// The triangles whose three corner angles all have |cot| < kMaxCot (sin of each angle >= 1/kMaxCot, roughly):
// the others are degenerate or slivers thin enough to be clamped, whose element matrix is not PSD.
Triangles laplacian_triangles(const Points& V, const Triangles& F) {
  std::vector<Eigen::Index> keep;
  keep.reserve(static_cast<size_t>(F.rows()));
  const double min_sin = 1.0 / kMaxCot;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      const Vec3 p = V.row(F(f, k)), q = V.row(F(f, (k + 1) % 3)), r = V.row(F(f, (k + 2) % 3));
      const Vec3 a = q - p, b = r - p;
      const double scale = a.norm() * b.norm();
      ok = scale > 0 && std::isfinite(scale) && a.cross(b).norm() >= min_sin * scale;
    }
    if (ok) keep.push_back(f);
  }
  Triangles out(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t k = 0; k < keep.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = F.row(keep[k]);
  return out;
}

/// The bone segments (parent joint -> child joint), by bone.
std::vector<Segment> bone_segments(const Skeleton& skeleton) {
  std::vector<Segment> seg(static_cast<size_t>(skeleton.bone_count()));
  for (int b = 0; b < skeleton.bone_count(); ++b) {
    const Bone& B = skeleton.bone(b);
    Segment& s = seg[b];
    s.a = skeleton.joint(B.parent_joint).position;
    s.e = skeleton.joint(B.child_joint).position;
    s.dir = s.e - s.a;
    s.len2 = s.dir.squaredNorm();
  }
  return seg;
}

/// Scale of the scene: mesh and skeleton together.
struct SceneScale {
  Vec3 centre;  // of the bounding box
  double eps;   // visibility segments are shortened by this at both ends
  double dmin;  // floor of a vertex's distance to its bones
};

SceneScale scene_scale(const Points& V, const Skeleton& skeleton) {
  Eigen::Vector3d lo = V.colwise().minCoeff().transpose(), hi = V.colwise().maxCoeff().transpose();
  for (const Joint& j : skeleton.joints()) lo = lo.cwiseMin(j.position), hi = hi.cwiseMax(j.position);
  double diag = (hi - lo).norm();
  if (!(diag > 0)) diag = 1.0;
  return {0.5 * (lo + hi), kSegmentEps * diag, kMinDistance * diag};
}

struct NearestBones {
  std::vector<Nearest> any;      // per vertex: the nearest bones by distance
  std::vector<Nearest> visible;  // per vertex: the nearest bones it sees (= any without visibility)
};

/// Stage 1: the nearest bones of every vertex by distance, and the nearest visible ones (Embree rays).
NearestBones nearest_bones(const Mesh& mesh, const std::vector<Segment>& seg, const SceneScale& scale,
                           const BoneHeatOptions& options, const ProgressCallback& progress, BoneHeatStats& stats) {
  const Points& V = mesh.V;
  const Triangles& F = mesh.F;
  const int nv = mesh.vertex_count();
  const int nb = static_cast<int>(seg.size());
  report_progress(progress, 0.0, "visibility");
  const auto t_vis = Clock::now();
  std::unique_ptr<Occluder> occluder;
  if (options.visibility) {
    occluder = std::make_unique<Occluder>(V, F, scale.centre);
    if (!occluder->ok()) occluder.reset();
  }
  stats.visibility_tested = occluder != nullptr;
  NearestBones out;
  std::vector<Nearest>& near_any = out.any;
  std::vector<Nearest>& near_vis = out.visible;
  near_any.resize(static_cast<size_t>(nv));
  near_vis.resize(static_cast<size_t>(nv));
  long long rays = 0;
  constexpr int kChunk = 16384;
  for (int begin = 0; begin < nv; begin += kChunk) {
    const int end = std::min(nv, begin + kChunk);
#pragma omp parallel reduction(+ : rays)
    {
      std::vector<double> dist(static_cast<size_t>(nb));
      std::vector<int> order(static_cast<size_t>(nb));
#pragma omp for schedule(dynamic, 256)
      for (int i = begin; i < end; ++i) {
        const Vec3 p = V.row(i).transpose();
        for (int b = 0; b < nb; ++b) dist[b] = (closest_point(seg[b], p) - p).norm();
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(),
                  [&](int x, int y) { return dist[x] < dist[y] || (dist[x] == dist[y] && x < y); });
        Nearest& na = near_any[i];
        na.distance = dist[order[0]];
        for (int r = 0; r < nb && na.count < kMaxTies; ++r) {
          if (dist[order[r]] > na.distance * (1 + kTieTolerance)) break;
          na.bones[na.count++] = order[r];
        }
        Nearest& nvis = near_vis[i];
        if (!occluder) {
          nvis = na;
          continue;
        }
        for (int r = 0; r < nb; ++r) {
          const int b = order[r];
          if (nvis.count > 0 && (dist[b] > nvis.distance * (1 + kTieTolerance) || nvis.count == kMaxTies)) break;
          ++rays;
          if (!occluder->visible(i, p, closest_point(seg[b], p), scale.eps)) continue;
          if (nvis.count == 0) nvis.distance = dist[b];
          nvis.bones[nvis.count++] = b;
        }
      }
    }
    report_progress(progress, 0.2 * end / nv, "visibility");
  }
  occluder.reset();
  stats.visibility_rays = rays;
  stats.seconds_visibility = seconds_since(t_vis);
  return out;
}

struct HeatSources {
  Triangles FL;                        // the triangles of the Laplacian (degenerate ones left out)
  std::vector<const Nearest*> source;  // per vertex: the bones it exchanges heat with (null: none)
  Eigen::VectorXd mh;                  // (3 M H)_ii
};

/// Stage 2: heat sources H and p, with the per-component fallback (a component that sees no bone takes
/// its heat from the nearest bones by distance).
HeatSources heat_sources(const Mesh& mesh, const std::vector<Segment>& seg, const NearestBones& near,
                         const SceneScale& scale, const BoneHeatOptions& options, BoneHeatStats& stats) {
  const Points& V = mesh.V;
  const Triangles& F = mesh.F;
  const int nv = mesh.vertex_count();
  // Triangles so thin that a cotangent would be clamped (cotangent.h) would make the Laplacian indefinite;
  // they have no area to diffuse over and are left out of it (and of the components).
  HeatSources h;
  h.FL = laplacian_triangles(V, F);
  const Triangles& FL = h.FL;
  int ncomp = 0;
  const std::vector<int> comp = components(nv, FL, ncomp);
  stats.components = ncomp;
  stats.degenerate_triangles = static_cast<int>(F.rows() - FL.rows());
  std::vector<char> anchored(static_cast<size_t>(ncomp), 0);
  for (int i = 0; i < nv; ++i)
    if (near.visible[i].count > 0)
      anchored[comp[i]] = 1;
    else
      ++stats.vertices_seeing_no_bone;
  std::vector<int> comp_size(static_cast<size_t>(ncomp), 0);
  for (int i = 0; i < nv; ++i) ++comp_size[comp[i]];
  // Loose parts: with several islands, one through which no bone passes (an eye, a detached horn, teeth
  // inside the head) takes its heat from the nearest bones by distance, not from whatever bone a few of
  // its vertices happen to see through a gap. Only when some island holds a bone (else: all as before).
  std::vector<char> holds(static_cast<size_t>(ncomp), 1);
  if (ncomp > 1) {
    std::vector<std::pair<Vec3, Vec3>> bones;
    for (const Segment& s : seg) bones.emplace_back(s.a, s.e);
    const std::vector<char> inside = detail::islands_holding_bones(V, F, comp, ncomp, bones);
    if (std::find(inside.begin(), inside.end(), 1) != inside.end()) holds = inside;
  }
  std::vector<char> by_distance(static_cast<size_t>(ncomp), 0);
  for (int c = 0; c < ncomp; ++c)
    if (!anchored[c] || !holds[c]) {
      by_distance[c] = 1;
      ++stats.fallback_components, stats.fallback_component_vertices += comp_size[c];
      stats.loose_islands += anchored[c] && !holds[c];
    }

  // source[i]: the bones vertex i exchanges heat with (empty: none).
  std::vector<const Nearest*>& source = h.source;
  source.assign(static_cast<size_t>(nv), nullptr);
  for (int i = 0; i < nv; ++i) {
    if (by_distance[comp[i]])
      source[i] = &near.any[i];
    else if (near.visible[i].count > 0)
      source[i] = &near.visible[i];
  }
  // A bone that no vertex sees (hidden behind internal faces, or outside a surface that faces away) would get
  // no weight at all: the vertices nearest to it by distance take their heat from their nearest bones by
  // distance instead.
  const int nb = static_cast<int>(seg.size());
  std::vector<char> sourced(static_cast<size_t>(nb), 0);
  for (int i = 0; i < nv; ++i)
    if (source[i])
      for (int t = 0; t < source[i]->count; ++t) sourced[source[i]->bones[t]] = 1;
  for (int b = 0; b < nb; ++b) {
    if (sourced[b]) continue;
    int taken = 0;
    for (int i = 0; i < nv; ++i)
      for (int t = 0; t < near.any[i].count; ++t)
        if (near.any[i].bones[t] == b) source[i] = &near.any[i], ++taken;
    if (taken > 0) stats.bones_seen_by_none.push_back(b);
  }
  // What each island weighted by distance was given: its vertices' nearest bones, most vertices first.
  std::vector<std::vector<int>> votes(static_cast<size_t>(ncomp));
  for (int i = 0; i < nv; ++i)
    if (by_distance[comp[i]]) {
      auto& v = votes[static_cast<size_t>(comp[i])];
      if (v.empty()) v.assign(static_cast<size_t>(nb), 0);
      for (int t = 0; t < near.any[i].count; ++t) ++v[near.any[i].bones[t]];
    }
  for (int c = 0; c < ncomp; ++c) {
    if (!by_distance[c]) continue;
    BoneHeatIsland isl;
    isl.vertices = comp_size[c];
    isl.holds_bone = holds[c] != 0;
    isl.sees_bone = anchored[c] != 0;
    const auto& v = votes[static_cast<size_t>(c)];
    std::vector<int> order(static_cast<size_t>(nb));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return v[x] > v[y]; });
    for (int k = 0; k < std::min(nb, 3); ++k)
      if (v[order[k]] > 0) isl.nearest_bones.push_back(order[k]);
    stats.islands_by_distance.push_back(std::move(isl));
  }

  Eigen::VectorXd area = barycentric_areas(V, F);
  const double mean_area = area.sum() / std::max(nv, 1);
  const double area_floor = (mean_area > 0 && std::isfinite(mean_area)) ? kAreaFloor * mean_area : 1e-30;
  Eigen::VectorXd& mh = h.mh;
  mh = Eigen::VectorXd::Zero(nv);  // (3 M H)_ii
  for (int i = 0; i < nv; ++i) {
    if (!source[i]) continue;
    const double d = std::max(source[i]->distance, scale.dmin);
    mh[i] = 3.0 * std::max(area[i], area_floor) * options.heat_constant / (d * d);  // 3 M H (see header)
  }
  return h;
}

/// Stage 3 for one cotangent policy: factor (L + M H) once, solve once per bone into W (#V by #bones).
/// False if the factorisation fails (an indefinite Laplacian) or a weight is not finite.
bool solve_heat(const Points& V, const HeatSources& h, WeightPolicy policy, int nb, const ProgressCallback& progress,
                BoneHeatStats& stats, Eigen::MatrixXd& W) {
  const int nv = static_cast<int>(V.rows());
  const auto t0 = Clock::now();
  Eigen::SparseMatrix<double> A = cotangent_laplacian(V, h.FL, policy);
  Eigen::SparseMatrix<double> D(nv, nv);
  std::vector<Eigen::Triplet<double>> diag_t;
  diag_t.reserve(static_cast<size_t>(nv));
  for (int i = 0; i < nv; ++i) diag_t.emplace_back(i, i, h.mh[i]);
  D.setFromTriplets(diag_t.begin(), diag_t.end());
  A += D;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  ldlt.compute(A);
  PackedLdlt factor;
  const bool factored = ldlt.info() == Eigen::Success && factor.pack(ldlt);
  stats.seconds_factor += seconds_since(t0);
  if (!factored) return false;
  // Right-hand sides in blocks of kBlock bones, one fused pass over the factor per block; the blocks run
  // in parallel, a round of them at a time so that progress can be reported (and cancelled) in between.
  const auto t1 = Clock::now();
  const int blocks = (nb + kBlock - 1) / kBlock;
  const int round = std::max(1, omp_get_max_threads());
  bool finite = true;
  for (int k0 = 0; k0 < blocks; k0 += round) {
    const int k1 = std::min(blocks, k0 + round);
#pragma omp parallel for schedule(dynamic, 1) reduction(&& : finite)
    for (int blk = k0; blk < k1; ++blk) {
      const int b0 = blk * kBlock;
      std::vector<double> y(static_cast<size_t>(kBlock) * nv, 0.0);
      for (int i = 0; i < nv; ++i) {
        const Nearest* src = h.source[i];
        if (!src) continue;
        for (int t = 0; t < src->count; ++t) {
          const int b = src->bones[t] - b0;
          if (b >= 0 && b < kBlock) y[static_cast<size_t>(kBlock) * factor.perm[i] + b] = h.mh[i] / src->count;
        }
      }
      factor.solve(y.data());
      for (int b = b0; b < std::min(nb, b0 + kBlock); ++b)
        for (int i = 0; i < nv; ++i) {
          const double w = y[static_cast<size_t>(kBlock) * factor.perm[i] + (b - b0)];
          W(i, b) = w;
          finite = finite && std::isfinite(w);
        }
    }
    const int done = std::min(nb, k1 * kBlock);
    report_progress(progress, std::min(1.0, 0.2 + 0.8 * done / nb),
                    "bone " + std::to_string(done) + "/" + std::to_string(nb));
  }
  stats.seconds_solve += seconds_since(t1);
  return finite;
}

/// Stage 4: clip to [0, 1]; where nothing is left (or a weight was not finite), the nearest (visible) bones
/// share the vertex equally.
void clip_and_fall_back(Eigen::MatrixXd& W, const NearestBones& near, const BoneHeatOptions& options,
                        BoneHeatStats& stats) {
  const int nv = static_cast<int>(W.rows()), nb = static_cast<int>(W.cols());
  for (int i = 0; i < nv; ++i) {
    double best = 0;
    bool finite = true;
    for (int b = 0; b < nb; ++b) {
      double& w = W(i, b);
      if (!std::isfinite(w)) {
        finite = false;
        w = 0;
      }
      w = std::clamp(w, 0.0, 1.0);
      best = std::max(best, w);
    }
    if (finite && best >= options.min_weight && best > 0) continue;
    ++stats.fallback_vertices;
    const Nearest& n = near.visible[i].count > 0 ? near.visible[i] : near.any[i];
    W.row(i).setZero();
    for (int k = 0; k < n.count; ++k) W(i, n.bones[k]) = 1.0 / n.count;
  }
}

void check_options(const Mesh& mesh, const Skeleton& skeleton, const BoneHeatOptions& options) {
  validate_mesh(mesh, "bone heat: mesh");
  if (skeleton.bone_count() < 1) throw InvalidInput("bone heat: the skeleton has no bones (needs two joints or more)");
  if (options.influences < 1 || options.influences > kMaxInfluences)
    throw InvalidInput("bone heat: influences must be 1.." + std::to_string(kMaxInfluences) + ", got " +
                       std::to_string(options.influences));
  if (!(options.min_weight >= 0 && options.min_weight < 1))
    throw InvalidInput("bone heat: min_weight must be in [0, 1)");
  if (!(options.heat_constant > 0) || !std::isfinite(options.heat_constant))
    throw InvalidInput("bone heat: heat_constant must be positive and finite");
}

}  // namespace

SkinWeights compute_bone_heat_weights(const Mesh& mesh, const Skeleton& skeleton, const BoneHeatOptions& options,
                                      const ProgressCallback& progress, BoneHeatStats* stats_out) {
  const auto t_start = Clock::now();
  check_options(mesh, skeleton, options);
  const int nv = mesh.vertex_count();
  const int nb = skeleton.bone_count();
  BoneHeatStats stats;
  stats.vertices = nv;
  stats.bones = nb;
  const std::vector<Segment> seg = bone_segments(skeleton);
  const SceneScale scale = scene_scale(mesh.V, skeleton);

  const NearestBones near = nearest_bones(mesh, seg, scale, options, progress, stats);
  const HeatSources heat = heat_sources(mesh, seg, near, scale, options, stats);
  report_progress(progress, 0.2, "factorising");
  Eigen::MatrixXd W(nv, nb);
  if (!solve_heat(mesh.V, heat, WeightPolicy::Raw, nb, progress, stats, W)) {
    stats.clamped_laplacian = true;
    report_progress(progress, 0.2, "factorising (clamped cotangents)");
    solve_heat(mesh.V, heat, WeightPolicy::Clamped, nb, progress, stats, W);
  }
  clip_and_fall_back(W, near, options, stats);

  SkinWeights result = skin_weights_from_dense(W, options.influences, options.min_weight);
  std::vector<char> used(static_cast<size_t>(nb), 0);
  for (int i = 0; i < nv; ++i)
    for (int s = 0; s < result.influences; ++s)
      if (result.weight(i, s) > 0) used[result.bone(i, s)] = 1;
  for (int b = 0; b < nb; ++b)
    if (!used[b]) stats.unweighted_bones.push_back(b);
  stats.message = bone_heat_message(stats, skeleton);
  stats.seconds_total = seconds_since(t_start);
  if (stats_out) *stats_out = stats;
  report_progress(progress, 1.0, "done");
  return result;
}

}  // namespace zoo
