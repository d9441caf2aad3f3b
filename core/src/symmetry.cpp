// The symmetry plane of a mesh and the mirror map of joints (symmetry.h).
#include "zoo/symmetry.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

#include "point_kd_tree.h"
#include "zoo/error.h"

namespace zoo {
namespace {

// Mean of the smallest `share` of the values (sorted partially).
double trimmed_mean(std::vector<double> v, double share) {
  if (v.empty()) return 0;
  const size_t k = std::max<size_t>(1, static_cast<size_t>(std::ceil(share * static_cast<double>(v.size()))));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k - 1), v.end());
  double s = 0;
  for (size_t i = 0; i < k; ++i) s += v[i];
  return s / static_cast<double>(k);
}

struct Scored {
  Vec3 point, normal;
  double score;
};

// Distance of each reflected sample to its nearest sample.
std::vector<double> reflected_distances(const Points& S, const detail::PointKdTree& tree, const Vec3& c, const Vec3& n,
                                        std::vector<int>* match = nullptr) {
  std::vector<double> d(static_cast<size_t>(S.rows()));
  if (match) match->resize(d.size());
  for (Eigen::Index i = 0; i < S.rows(); ++i) {
    const Vec3 p = S.row(i).transpose();
    const Vec3 r = p - 2.0 * (p - c).dot(n) * n;
    double d2 = 0;
    const int j = tree.nearest(r, &d2);
    d[static_cast<size_t>(i)] = std::sqrt(d2);
    if (match) (*match)[static_cast<size_t>(i)] = j;
  }
  return d;
}

Vec3 perpendicular_to(const Vec3& n, const std::optional<Vec3>& up) {
  if (!up) return n.normalized();
  const Vec3 u = up->normalized();
  const Vec3 p = n - n.dot(u) * u;
  return p.norm() < 1e-9 ? Vec3::Zero() : p.normalized();
}

}  // namespace

Points sample_surface(const Mesh& mesh, int count, unsigned seed) {
  validate_mesh(mesh, "surface to sample");
  if (count < 1) throw InvalidInput("sample_surface: count must be >= 1");
  std::vector<double> cumulative(static_cast<size_t>(mesh.face_count()));
  double total = 0;
  for (int f = 0; f < mesh.face_count(); ++f) {
    const Vec3 a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative[static_cast<size_t>(f)] = total;
  }
  if (!(total > 0) || !std::isfinite(total)) throw InvalidInput("sample_surface: the mesh has no area");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Points S(count, 3);
  for (int i = 0; i < count; ++i) {
    const double x = uni(rng) * total;
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), x);
    const int f = static_cast<int>(std::min<long>(it - cumulative.begin(), mesh.face_count() - 1));
    double u = uni(rng), v = uni(rng);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Vec3 a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    S.row(i) = (a + u * (b - a) + v * (c - a)).transpose();
  }
  return S;
}

SymmetryPlane find_symmetry_plane(const Mesh& mesh, const SymmetryOptions& options) {
  if (options.samples < 100) throw InvalidInput("symmetry: samples must be >= 100");
  if (!(options.inlier_share > 0 && options.inlier_share <= 1))
    throw InvalidInput("symmetry: inlier_share must be in (0, 1]");
  if (options.up && !(options.up->norm() > 0 && options.up->allFinite()))
    throw InvalidInput("symmetry: up must be a non-zero vector");
  const Points S = sample_surface(mesh, options.samples);
  const detail::PointKdTree tree(S);
  const Vec3 centroid = S.colwise().mean().transpose();
  const Points X = S.rowwise() - centroid.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(X.transpose() * X);

  std::vector<Vec3> candidates;
  auto add = [&](const Vec3& n) {
    const Vec3 m = perpendicular_to(n, options.up);
    if (m.norm() < 0.5) return;
    for (const Vec3& c : candidates)
      if (std::abs(c.dot(m)) > 0.9999) return;
    candidates.push_back(m);
  };
  for (int k = 0; k < 3; ++k) add(pca.eigenvectors().col(k));
  for (int k = 0; k < 3; ++k) add(Vec3::Unit(k));
  if (options.up) {
    const Vec3 u = options.up->normalized();
    const Points H = X - (X * u) * u.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> hp(H.transpose() * H);
    for (int k = 0; k < 3; ++k) add(hp.eigenvectors().col(k));
    // Directions between the principal ones (45°), for shapes whose principal axes are ambiguous.
    const Vec3 a = perpendicular_to(hp.eigenvectors().col(2), options.up);
    const Vec3 b = u.cross(a);
    add((a + b).normalized());
    add((a - b).normalized());
  }

  std::vector<Scored> scored;
  for (const Vec3& n : candidates)
    scored.push_back({centroid, n, trimmed_mean(reflected_distances(S, tree, centroid, n), options.inlier_share)});
  std::sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) { return a.score < b.score; });

  // Reflective ICP on the best three candidates.
  Scored best = scored.front();
  const size_t refine = std::min<size_t>(3, scored.size());
  for (size_t r = 0; r < refine; ++r) {
    Scored cur = scored[r];
    for (int it = 0; it < options.refine_iterations; ++it) {
      std::vector<int> match;
      const std::vector<double> d = reflected_distances(S, tree, cur.point, cur.normal, &match);
      std::vector<double> sorted = d;
      const size_t k = std::max<size_t>(1, static_cast<size_t>(options.inlier_share * static_cast<double>(d.size())));
      std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k - 1), sorted.end());
      const double cut = sorted[k - 1];
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      Vec3 mid = Vec3::Zero();
      int used = 0;
      for (size_t i = 0; i < d.size(); ++i) {
        if (d[i] > cut) continue;
        const Vec3 p = S.row(static_cast<Eigen::Index>(i)).transpose(), q = S.row(match[i]).transpose();
        const Vec3 diff = p - q;
        C += diff * diff.transpose();
        mid += 0.5 * (p + q);
        ++used;
      }
      if (used < 3) break;
      mid /= used;
      // Pairs on the plane (p ≈ q) add nothing; the pair differences of mirrored samples point along the normal.
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
      Vec3 n = perpendicular_to(es.eigenvectors().col(2), options.up);
      if (n.norm() < 0.5) break;
      if (n.dot(cur.normal) < 0) n = -n;
      const Scored next{mid, n, trimmed_mean(reflected_distances(S, tree, mid, n), options.inlier_share)};
      if (!(next.score < cur.score)) break;
      const bool converged = next.normal.dot(cur.normal) > 1 - 1e-10 && (next.point - cur.point).norm() < 1e-9;
      cur = next;
      if (converged) break;
    }
    if (cur.score < best.score) best = cur;
  }

  std::vector<double> own(static_cast<size_t>(S.rows()));
  for (Eigen::Index i = 0; i < S.rows(); ++i) {
    double d2 = 0;
    tree.nearest(S.row(i).transpose(), &d2, static_cast<int>(i));
    own[static_cast<size_t>(i)] = std::sqrt(d2);
  }
  SymmetryPlane out;
  out.point = centroid + (best.point - centroid).dot(best.normal) * best.normal;  // nearest the centroid
  out.normal = best.normal;
  out.error = best.score;
  out.spacing = trimmed_mean(own, options.inlier_share);
  const double ratio = out.spacing > 0 ? out.error / out.spacing : 0.0;
  out.confidence = std::clamp((3.0 - ratio) / 2.0, 0.0, 1.0);
  return out;
}

namespace {
// Length of the side suffix ("L"/"R" after '.' or '_'), 0 if none; *side gets 'L' or 'R'.
size_t side_suffix(std::string_view name, char* side) {
  if (name.size() < 3) return 0;
  const char sep = name[name.size() - 2], c = name.back();
  if (sep != '.' && sep != '_') return 0;
  if (c == 'L' || c == 'l' || c == 'R' || c == 'r') {
    if (side) *side = (c == 'L' || c == 'l') ? 'L' : 'R';
    return 2;
  }
  return 0;
}
}  // namespace

bool has_side_suffix(std::string_view name) { return side_suffix(name, nullptr) > 0; }

std::string mirror_name(std::string_view name) {
  char side = 0;
  if (!side_suffix(name, &side)) return std::string(name);
  std::string out(name);
  const char c = out.back();
  out.back() = c == 'L' ? 'R' : c == 'R' ? 'L' : c == 'l' ? 'r' : 'l';
  return out;
}

std::vector<int> mirror_joint_map(const Skeleton& skeleton, const SymmetryPlane& plane, double tolerance) {
  if (tolerance < 0) tolerance = 0.05 * skeleton.scale();
  const int n = skeleton.joint_count();
  std::vector<int> twin(static_cast<size_t>(n), -1);
  for (int j = 0; j < n; ++j) {
    const Joint& joint = skeleton.joint(j);
    if (has_side_suffix(joint.name)) {
      const int k = skeleton.find(mirror_name(joint.name));
      if (k >= 0) {
        twin[static_cast<size_t>(j)] = k;
        continue;
      }
    }
    if (std::abs(plane.signed_distance(joint.position)) <= tolerance && !has_side_suffix(joint.name)) {
      twin[static_cast<size_t>(j)] = j;
      continue;
    }
    const Vec3 r = plane.reflect(joint.position);
    double best = tolerance;
    for (int k = 0; k < n; ++k) {
      if (k == j) continue;
      // A joint named for one side never twins a joint of the same side.
      char sj = 0, sk = 0;
      if (side_suffix(joint.name, &sj) && side_suffix(skeleton.joint(k).name, &sk) && sj == sk) continue;
      const double d = (skeleton.joint(k).position - r).norm();
      if (d <= best) best = d, twin[static_cast<size_t>(j)] = k;
    }
  }
  return twin;
}

}  // namespace zoo
