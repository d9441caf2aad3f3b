#include "zoo/mesh_raycast.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "embree_scene.h"
#include "zoo/error.h"

namespace zoo {

namespace {

constexpr int kMaxHits = 1024;

// Möller–Trumbore in double; returns t > 0 of the crossing or a negative value.
double ray_triangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return -1;
  const double inv = 1.0 / det;
  const Vec3 s = o - a;
  const double u = s.dot(p) * inv;
  if (u < 0 || u > 1) return -1;
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0 || u + v > 1) return -1;
  return e2.dot(q) * inv;
}

}  // namespace

struct MeshRayCaster::Impl {
  Mesh mesh;
  double diag = 1;
  std::unique_ptr<detail::EmbreeScene> scene;  // nullptr or !ok(): brute force

  bool entry(int f, const Vec3& d) const {
    const Vec3 a = mesh.V.row(mesh.F(f, 0)).transpose(), b = mesh.V.row(mesh.F(f, 1)).transpose(),
               c = mesh.V.row(mesh.F(f, 2)).transpose();
    return (b - a).cross(c - a).dot(d) < 0;
  }
};

MeshRayCaster::MeshRayCaster(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  validate_mesh(mesh, "ray caster mesh");
  impl_->mesh = mesh;
  const Vec3 lo = mesh.V.colwise().minCoeff().transpose(), hi = mesh.V.colwise().maxCoeff().transpose();
  impl_->diag = std::max(bounding_box_diagonal(mesh.V), 1e-12);
  impl_->scene = std::make_unique<detail::EmbreeScene>(impl_->mesh.V, impl_->mesh.F, 0.5 * (lo + hi));
  if (!impl_->scene->ok()) impl_->scene.reset();
}

MeshRayCaster::~MeshRayCaster() = default;

bool MeshRayCaster::accelerated() const { return impl_->scene != nullptr; }
const Mesh& MeshRayCaster::mesh() const { return impl_->mesh; }

std::vector<RayHit> MeshRayCaster::all_hits(const Vec3& origin, const Vec3& direction) const {
  std::vector<RayHit> hits;
  const double len = direction.norm();
  if (!(len > 0) || !direction.allFinite() || !origin.allFinite()) return hits;
  const Vec3 d = direction / len;
  const double merge = 1e-7 * impl_->diag;
  const Mesh& m = impl_->mesh;
  if (impl_->scene) {
    // Closest hit, then again from just past it, until the ray leaves the mesh. Each step moves tnear past
    // the previous hit by a tiny relative amount (float scene), so a crossing is never reported twice.
    const Vec3 o = origin - impl_->scene->origin();
    float tnear = 0.f;
    const float step = static_cast<float>(std::max(1e-6 * impl_->diag, 1e-30));
    while (static_cast<int>(hits.size()) < kMaxHits) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      RTCRayHit rh;
      rh.ray.org_x = static_cast<float>(o.x());
      rh.ray.org_y = static_cast<float>(o.y());
      rh.ray.org_z = static_cast<float>(o.z());
      rh.ray.dir_x = static_cast<float>(d.x());
      rh.ray.dir_y = static_cast<float>(d.y());
      rh.ray.dir_z = static_cast<float>(d.z());
      rh.ray.tnear = tnear;
      rh.ray.tfar = std::numeric_limits<float>::infinity();
      rh.ray.time = 0.f;
      rh.ray.mask = 0xFFFFFFFFu;
      rh.ray.id = 0;
      rh.ray.flags = 0;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(impl_->scene->scene(), &ctx, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
      const int f = static_cast<int>(rh.hit.primID);
      // Refine t in double with the plane of the triangle that was hit (the float t is only good to ~1e-7
      // relative; the plane, unlike a barycentric test, also works for a hit on the triangle's edge).
      const Vec3 a = m.V.row(m.F(f, 0)).transpose();
      const Vec3 n = (m.V.row(m.F(f, 1)).transpose() - a).cross(m.V.row(m.F(f, 2)).transpose() - a);
      const double nd = n.dot(d);
      double t = std::abs(nd) > 1e-12 * n.norm() ? n.dot(a - origin) / nd : -1.0;
      if (!(t > 0) || std::abs(t - rh.ray.tfar) > 1e-4 * impl_->diag + 1e-5 * rh.ray.tfar) t = rh.ray.tfar;
      if (hits.empty() || t - hits.back().t > merge) hits.push_back({t, f, impl_->entry(f, d)});
      tnear = std::max(rh.ray.tfar + step, std::nextafter(rh.ray.tfar, std::numeric_limits<float>::infinity()));
    }
  } else {
    for (int f = 0; f < m.F.rows(); ++f) {
      const double t = ray_triangle(origin, d, m.V.row(m.F(f, 0)).transpose(), m.V.row(m.F(f, 1)).transpose(),
                                    m.V.row(m.F(f, 2)).transpose());
      if (t > 0) hits.push_back({t, f, impl_->entry(f, d)});
    }
    std::sort(hits.begin(), hits.end(), [](const RayHit& a, const RayHit& b) { return a.t < b.t; });
    std::vector<RayHit> unique;
    for (const RayHit& h : hits)
      if (unique.empty() || h.t - unique.back().t > merge) unique.push_back(h);
    if (static_cast<int>(unique.size()) > kMaxHits) unique.resize(kMaxHits);
    hits = std::move(unique);
  }
  return hits;
}

std::optional<Vec3> MeshRayCaster::volume_midpoint(const Vec3& origin, const Vec3& direction) const {
  const double len = direction.norm();
  if (!(len > 0)) return std::nullopt;
  return zoo::volume_midpoint(all_hits(origin, direction), origin, direction / len);
}

std::optional<Vec3> volume_midpoint(const std::vector<RayHit>& hits, const Vec3& origin, const Vec3& unit_direction) {
  if (hits.size() < 2) return std::nullopt;
  for (size_t i = 0; i < hits.size(); ++i) {
    if (!hits[i].entry) continue;
    for (size_t k = i + 1; k < hits.size(); ++k)
      if (!hits[k].entry) return origin + 0.5 * (hits[i].t + hits[k].t) * unit_direction;
    break;  // entered but never left (an open mesh): fall back below
  }
  return origin + 0.5 * (hits[0].t + hits[1].t) * unit_direction;
}

}  // namespace zoo
