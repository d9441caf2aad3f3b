#include "zoo/pseudo_mesh.h"

#include <Eigen/SVD>
#include <algorithm>
#include <charconv>
#include <cmath>

#include "text_file_util.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"

namespace zoo {
namespace {

// Two bones share a ring at their joint if the chain bends there by at most 120° (cos of the bend >= -0.5;
// the ring tilts by half the bend, at most 60°) — animals' feet and heads bend by ~90°. Sharper folds, and
// short boxes that a tilted ring would fold over (kMinAxialGap), get a ring per bone instead.
constexpr double kShareMinCos = -0.5;
// Along the bone, every side of a box must be at least this fraction of the bone's length.
constexpr double kMinAxialGap = 0.25;

struct Ring {
  int joint = -1;
  Vec3 n = Vec3::UnitZ();  // plane normal (unoriented for the geometry)
  Vec3 t = Vec3::UnitX();  // in-plane frame; vertex k = centre + delta * {t, b, -t, -b}[k]
  Vec3 b = Vec3::UnitY();
  Vec3 cap_dir = Vec3::UnitZ();  // the cap's triangles face this way
  double delta = 0;
  bool shared = false;  // used by two bones (tilted between them)
  Vec3 vertex(const Vec3& centre, int k) const {
    switch (k & 3) {
      case 0: return centre + delta * t;
      case 1: return centre + delta * b;
      case 2: return centre - delta * t;
      default: return centre - delta * b;
    }
  }
};

struct Plan {
  std::vector<Ring> rings;
  std::vector<int> start_ring, end_ring;  // per bone
};

// Rotates the frame of `src` minimally onto the plane with normal n (the sign of src.n is free).
void transport_frame(const Ring& src, Ring& dst) {
  const Vec3 s = src.n.dot(dst.n) >= 0 ? src.n : Vec3(-src.n);
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(s, dst.n);
  Vec3 t = q * src.t;
  t = (t - t.dot(dst.n) * dst.n).normalized();
  Vec3 b = q * src.b;
  b = b - b.dot(dst.n) * dst.n - b.dot(t) * t;
  dst.t = t;
  dst.b = b.normalized();
}

void root_frame(Ring& r) {
  // The world axis least aligned with the normal, made perpendicular to it: deterministic and well defined.
  Eigen::Index axis = 0;
  r.n.cwiseAbs().minCoeff(&axis);
  Vec3 t = Vec3::Unit(axis);
  r.t = (t - t.dot(r.n) * r.n).normalized();
  r.b = r.n.cross(r.t);
}

bool same_delta(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(a, b); }

Plan make_plan(const Skeleton& s, const std::vector<Vec3>& dir, const std::vector<double>& bone_delta,
               const std::vector<char>& allow_share) {
  Plan plan;
  plan.start_ring.assign(s.bone_count(), -1);
  plan.end_ring.assign(s.bone_count(), -1);
  auto add_ring = [&](int joint, const Vec3& n, const Vec3& cap_dir, double delta) {
    Ring r;
    r.joint = joint;
    r.n = n.normalized();
    r.cap_dir = cap_dir;
    r.delta = delta;
    plan.rings.push_back(r);
    return static_cast<int>(plan.rings.size()) - 1;
  };

  for (int j : s.topological_order()) {
    const std::vector<int>& kids = s.children(j);
    int main_ring = -1;
    std::vector<int> done;  // child bones that already have their start ring
    const int pb = s.bone_of_joint(j);
    if (pb >= 0) {
      // Entry ring: the parent bone's end ring, shared with the straightest child that bends <= 120°.
      const Vec3& din = dir[pb];
      int chain = -1;
      double best = kShareMinCos;
      if (allow_share[j])
        for (int c : kids) {
          const int cb = s.bone_of_joint(c);
          const double d = din.dot(dir[cb]);
          if (d >= best && same_delta(bone_delta[pb], bone_delta[cb])) {
            best = d;
            chain = cb;
          }
        }
      const Vec3 n = chain >= 0 ? Vec3(din + dir[chain]) : din;
      main_ring = add_ring(j, n, din, bone_delta[pb]);
      transport_frame(plan.rings[plan.start_ring[pb]], plan.rings[main_ring]);
      plan.end_ring[pb] = main_ring;
      if (chain >= 0) {
        plan.rings[main_ring].shared = true;
        plan.start_ring[chain] = main_ring;
        done.push_back(chain);
      }
    } else {
      // Root: one ring shared by the two children that point most nearly apart (>= 60° apart: a bend of
      // <= 120° through the root), else the first child's own ring.
      int a = -1, b = -1;
      double best = -kShareMinCos;
      if (allow_share[j])
        for (size_t x = 0; x < kids.size(); ++x)
          for (size_t y = x + 1; y < kids.size(); ++y) {
            const int bx = s.bone_of_joint(kids[x]), by = s.bone_of_joint(kids[y]);
            const double d = dir[bx].dot(dir[by]);
            if (d <= best && same_delta(bone_delta[bx], bone_delta[by])) {
              best = d;
              a = bx;
              b = by;
            }
          }
      if (a >= 0) {
        main_ring = add_ring(j, dir[b] - dir[a], dir[b], bone_delta[a]);
        plan.rings[main_ring].shared = true;
        plan.start_ring[a] = plan.start_ring[b] = main_ring;
        done = {a, b};
      } else {
        const int first = s.bone_of_joint(kids.front());
        main_ring = add_ring(j, dir[first], -dir[first], bone_delta[first]);
        plan.start_ring[first] = main_ring;
        done = {first};
      }
      root_frame(plan.rings[main_ring]);
    }
    // Hub rings: every other child bone starts with a ring of its own, perpendicular to it, capped to the
    // same centre vertex.
    for (int c : kids) {
      const int cb = s.bone_of_joint(c);
      if (std::find(done.begin(), done.end(), cb) != done.end()) continue;
      const int r = add_ring(j, dir[cb], -dir[cb], bone_delta[cb]);
      transport_frame(plan.rings[main_ring], plan.rings[r]);
      plan.start_ring[cb] = r;
    }
  }
  return plan;
}

// A joint whose shared ring makes some box fold (a side shorter along the bone than kMinAxialGap of its
// length), or -1 if every box is sound.
int folding_joint(const Skeleton& s, const Plan& plan, const std::vector<Vec3>& dir) {
  for (int bi = 0; bi < s.bone_count(); ++bi) {
    const Bone& B = s.bone(bi);
    const Vec3 p = s.joint(B.parent_joint).position, c = s.joint(B.child_joint).position;
    const double L = s.bone_length(bi);
    const Ring& S = plan.rings[plan.start_ring[bi]];
    const Ring& E = plan.rings[plan.end_ring[bi]];
    bool ok = true;
    for (int k = 0; k < 4 && ok; ++k) ok = (E.vertex(c, k) - S.vertex(p, k)).dot(dir[bi]) >= kMinAxialGap * L;
    if (ok) continue;
    const double tilt_s = S.shared ? 1 - std::abs(S.n.dot(dir[bi])) : -1;
    const double tilt_e = E.shared ? 1 - std::abs(E.n.dot(dir[bi])) : -1;
    if (tilt_s < 0 && tilt_e < 0) continue;  // cannot happen: untilted rings give gaps of exactly L
    return tilt_s >= tilt_e ? S.joint : E.joint;
  }
  return -1;
}

void add_triangle(std::vector<Eigen::Vector3i>& tris, const Points& V, int a, int b, int c, const Vec3& facing) {
  const Vec3 n = (V.row(b) - V.row(a)).transpose().cross((V.row(c) - V.row(a)).transpose());
  if (n.dot(facing) < 0) std::swap(b, c);
  tris.emplace_back(a, b, c);
}

double point_segment_distance(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (x - (a + t * ab)).norm();
}

bool spans_3d(const Points& V, const std::vector<int>& idx) {
  if (idx.size() < 4) return false;
  Eigen::MatrixXd P(idx.size(), 3);
  for (size_t k = 0; k < idx.size(); ++k) P.row(k) = V.row(idx[k]);
  P.rowwise() -= P.colwise().mean();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(P);
  const auto sv = svd.singularValues();
  return sv(0) > 0 && sv(2) > 1e-6 * sv(0);
}

}  // namespace

double default_pseudo_delta(const Skeleton& skeleton) {
  if (skeleton.bone_count() == 0) throw InvalidInput("pseudo mesh: the skeleton has no bone");
  double sum = 0;
  for (int b = 0; b < skeleton.bone_count(); ++b) sum += skeleton.bone_length(b);
  return 0.25 * sum / skeleton.bone_count();
}

PseudoMesh build_pseudo_mesh(const Skeleton& s, const PseudoMeshOptions& options) {
  if (s.bone_count() == 0) throw InvalidInput("pseudo mesh: the skeleton has no bone");
  const double scale = s.scale();
  std::vector<Vec3> dir(s.bone_count());
  for (int b = 0; b < s.bone_count(); ++b) {
    const double L = s.bone_length(b);
    if (!(L > 1e-9 * scale) || !std::isfinite(L))
      throw InvalidInput("pseudo mesh: bone '" + s.joint(s.bone(b).parent_joint).name + "' -> '" +
                         s.joint(s.bone(b).child_joint).name + "' has zero length (its joints coincide)");
    dir[b] = (s.joint(s.bone(b).child_joint).position - s.joint(s.bone(b).parent_joint).position) / L;
  }
  if (!std::isfinite(options.delta) || options.delta < 0)
    throw InvalidInput("pseudo mesh: delta must be a finite number >= 0 (0: default), got " +
                       std::to_string(options.delta));
  const double delta = options.delta > 0 ? options.delta : default_pseudo_delta(s);
  std::vector<double> bone_delta(s.bone_count(), delta);
  for (const auto& [b, d] : options.bone_delta) {
    if (b < 0 || b >= s.bone_count())
      throw InvalidInput("pseudo mesh: delta override for bone " + std::to_string(b) + ", but the skeleton has " +
                         std::to_string(s.bone_count()) + " bones");
    if (!std::isfinite(d) || d <= 0)
      throw InvalidInput("pseudo mesh: delta override for bone " + std::to_string(b) + " ('" +
                         s.joint(s.bone(b).child_joint).name + "') must be finite and > 0, got " + std::to_string(d));
    bone_delta[b] = d;
  }

  // Share rings where possible; un-share, one joint at a time, where a tilted ring folds a short box.
  std::vector<char> allow_share(s.joint_count(), 1);
  Plan plan = make_plan(s, dir, bone_delta, allow_share);
  for (int bad; (bad = folding_joint(s, plan, dir)) >= 0;) {
    allow_share[bad] = 0;
    plan = make_plan(s, dir, bone_delta, allow_share);
  }

  // Vertices: joint centres first, then 4 per ring.
  const int nj = s.joint_count();
  const int nv = nj + 4 * static_cast<int>(plan.rings.size());
  PseudoMesh pm;
  pm.delta = delta;
  pm.mesh.V.resize(nv, 3);
  pm.joint_vertex.resize(nj);
  for (int j = 0; j < nj; ++j) {
    pm.mesh.V.row(j) = s.joint(j).position.transpose();
    pm.joint_vertex[j] = j;
  }
  auto ring_vertex = [&](int r, int k) { return nj + 4 * r + (k & 3); };
  for (int r = 0; r < static_cast<int>(plan.rings.size()); ++r)
    for (int k = 0; k < 4; ++k)
      pm.mesh.V.row(ring_vertex(r, k)) = plan.rings[r].vertex(s.joint(plan.rings[r].joint).position, k).transpose();

  std::vector<Eigen::Vector3i> tris;
  tris.reserve(4 * plan.rings.size() + 8 * s.bone_count());
  for (int r = 0; r < static_cast<int>(plan.rings.size()); ++r)  // caps
    for (int k = 0; k < 4; ++k)
      add_triangle(tris, pm.mesh.V, plan.rings[r].joint, ring_vertex(r, k), ring_vertex(r, k + 1),
                   plan.rings[r].cap_dir);
  for (int b = 0; b < s.bone_count(); ++b) {  // box sides, facing away from the bone's axis
    const Vec3 p = s.joint(s.bone(b).parent_joint).position;
    const int S = plan.start_ring[b], E = plan.end_ring[b];
    for (int k = 0; k < 4; ++k) {
      const int s0 = ring_vertex(S, k), s1 = ring_vertex(S, k + 1), e0 = ring_vertex(E, k), e1 = ring_vertex(E, k + 1);
      const Vec3 mid =
          0.25 * (pm.mesh.V.row(s0) + pm.mesh.V.row(s1) + pm.mesh.V.row(e0) + pm.mesh.V.row(e1)).transpose();
      const Vec3 out = mid - (p + dir[b] * (mid - p).dot(dir[b]));
      // Diagonals alternate from side to side (a zigzag, mirror-symmetric): with every side split the same
      // way the box is chiral, bending couples into twist, and ARAP lets joint-handle chains roll freely.
      if (k % 2 == 0) {
        add_triangle(tris, pm.mesh.V, s0, s1, e1, out);
        add_triangle(tris, pm.mesh.V, s0, e1, e0, out);
      } else {
        add_triangle(tris, pm.mesh.V, s0, s1, e0, out);
        add_triangle(tris, pm.mesh.V, s1, e1, e0, out);
      }
    }
  }
  pm.mesh.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t f = 0; f < tris.size(); ++f) pm.mesh.F.row(static_cast<Eigen::Index>(f)) = tris[f].transpose();

  // Maps.
  pm.vertex_bones.assign(nv, {});
  pm.bone_vertices.assign(s.bone_count(), {});
  for (int b = 0; b < s.bone_count(); ++b) {
    auto& bv = pm.bone_vertices[b];
    bv = {s.bone(b).parent_joint, s.bone(b).child_joint};
    for (int k = 0; k < 4; ++k) {
      bv.push_back(ring_vertex(plan.start_ring[b], k));
      bv.push_back(ring_vertex(plan.end_ring[b], k));
    }
    std::sort(bv.begin(), bv.end());
    for (int v : bv) pm.vertex_bones[v].push_back(b);
  }
  for (auto& vb : pm.vertex_bones) std::sort(vb.begin(), vb.end());
  validate_mesh(pm.mesh, "pseudo mesh");
  return pm;
}

// ---------------------------------------------------------------------------------------------------------

void assign_pseudo_mesh_bones(PseudoMesh& pm, const Skeleton& s) {
  const Points& V = pm.mesh.V;
  const Triangles& F = pm.mesh.F;
  const int nv = static_cast<int>(V.rows());
  const int nb = s.bone_count();
  pm.vertex_bones.assign(nv, {});
  pm.bone_vertices.assign(nb, {});
  if (nb == 0) return;
  auto seg_dist = [&](const Vec3& x, int b) {
    return point_segment_distance(x, s.joint(s.bone(b).parent_joint).position, s.joint(s.bone(b).child_joint).position);
  };
  auto nearest_bone = [&](const Vec3& x) {
    int best = 0;
    double d = seg_dist(x, 0);
    for (int b = 1; b < nb; ++b)
      if (const double e = seg_dist(x, b); e < d) {
        d = e;
        best = b;
      }
    return best;
  };
  // Centre vertices: every bone at their joint.
  std::vector<char> is_centre(nv, 0);
  for (int j = 0; j < s.joint_count(); ++j) {
    const int v = pm.joint_vertex.at(j);
    is_centre[v] = 1;
    if (s.bone_of_joint(j) >= 0) pm.vertex_bones[v].push_back(s.bone_of_joint(j));
    for (int c : s.children(j)) pm.vertex_bones[v].push_back(s.bone_of_joint(c));
  }
  // Which joint each ring vertex sits at: the joints whose centre vertex shares a triangle with it (the
  // ring's cap), else the nearest joint.
  std::vector<int> joint_of_centre(nv, -1);
  for (int j = 0; j < s.joint_count(); ++j) joint_of_centre[pm.joint_vertex[j]] = j;
  std::vector<std::vector<int>> at_joint(nv);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l)
        if (const int j = joint_of_centre[F(f, l)]; j >= 0 && !is_centre[F(f, k)]) at_joint[F(f, k)].push_back(j);
  for (int v = 0; v < nv; ++v) {
    auto& aj = at_joint[v];
    std::sort(aj.begin(), aj.end());
    aj.erase(std::unique(aj.begin(), aj.end()), aj.end());
    if (!aj.empty() || is_centre[v]) continue;
    int best = 0;
    for (int j = 1; j < s.joint_count(); ++j)
      if ((V.row(v).transpose() - s.joint(j).position).squaredNorm() <
          (V.row(v).transpose() - s.joint(best).position).squaredNorm())
        best = j;
    aj.push_back(best);
  }
  // Box sides: a triangle without a centre vertex joins rings at the two joints of one bone, and belongs
  // (with its vertices) to that bone; if its rings do not name exactly one bone, to the bone nearest to its
  // centroid.
  std::vector<char> covered(nv, 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    if (is_centre[F(f, 0)] || is_centre[F(f, 1)] || is_centre[F(f, 2)]) continue;
    std::vector<int> joints;
    for (int k = 0; k < 3; ++k) joints.insert(joints.end(), at_joint[F(f, k)].begin(), at_joint[F(f, k)].end());
    std::sort(joints.begin(), joints.end());
    joints.erase(std::unique(joints.begin(), joints.end()), joints.end());
    int bone = -1, found = 0;
    for (int j : joints) {
      const int b = s.bone_of_joint(j);
      if (b >= 0 && std::binary_search(joints.begin(), joints.end(), s.bone(b).parent_joint)) {
        bone = b;
        ++found;
      }
    }
    if (found != 1) bone = nearest_bone((V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))).transpose() / 3.0);
    for (int k = 0; k < 3; ++k) {
      pm.vertex_bones[F(f, k)].push_back(bone);
      covered[F(f, k)] = 1;
    }
  }
  // Anything else (no side triangle): the nearest bone segment(s), ties within 2%.
  const double eps = 1e-9 * std::max(s.scale(), bounding_box_diagonal(V));
  std::vector<double> radial;  // distance of ring vertices from their nearest bone, for delta
  for (int v = 0; v < nv; ++v) {
    if (is_centre[v]) continue;
    const Vec3 x = V.row(v).transpose();
    double dmin = seg_dist(x, 0);
    for (int b = 1; b < nb; ++b) dmin = std::min(dmin, seg_dist(x, b));
    radial.push_back(dmin);
    if (covered[v]) continue;
    for (int b = 0; b < nb; ++b)
      if (seg_dist(x, b) <= 1.02 * dmin + eps) pm.vertex_bones[v].push_back(b);
  }
  for (int v = 0; v < nv; ++v) {
    auto& vb = pm.vertex_bones[v];
    std::sort(vb.begin(), vb.end());
    vb.erase(std::unique(vb.begin(), vb.end()), vb.end());
    for (int b : vb) pm.bone_vertices[b].push_back(v);
  }
  // A bone whose set does not span 3D takes the vertices nearest to its segment until it does.
  for (int b = 0; b < nb; ++b) {
    auto& bv = pm.bone_vertices[b];
    if (spans_3d(V, bv)) continue;
    std::vector<std::pair<double, int>> order;
    order.reserve(nv);
    for (int v = 0; v < nv; ++v) order.emplace_back(seg_dist(V.row(v).transpose(), b), v);
    std::sort(order.begin(), order.end());
    for (const auto& [d, v] : order) {
      if (std::binary_search(bv.begin(), bv.end(), v)) continue;
      bv.insert(std::upper_bound(bv.begin(), bv.end(), v), v);
      auto& vb = pm.vertex_bones[v];
      vb.insert(std::upper_bound(vb.begin(), vb.end(), b), b);
      if (spans_3d(V, bv)) break;
    }
  }
  if (radial.empty()) {
    pm.delta = 0;
  } else {
    std::nth_element(radial.begin(), radial.begin() + radial.size() / 2, radial.end());
    pm.delta = radial[radial.size() / 2];
  }
}

std::vector<int> read_match_file(const std::string& path, int joint_count, int vertex_count) {
  const std::string text = detail::read_text_file(path, "match file");
  // Lines with their numbers; blank lines skipped.
  struct L {
    int number;
    std::vector<std::string> tok;
  };
  std::vector<L> lines;
  {
    int number = 0;
    size_t pos = 0;
    while (pos <= text.size()) {
      size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      ++number;
      L l{number, {}};
      size_t i = pos;
      while (i < end) {
        while (i < end && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        size_t k = i;
        while (k < end && !std::isspace(static_cast<unsigned char>(text[k]))) ++k;
        if (k > i) l.tok.push_back(text.substr(i, k - i));
        i = k;
      }
      if (!l.tok.empty()) lines.push_back(std::move(l));
      if (end == text.size()) break;
      pos = end + 1;
    }
  }
  auto integer = [&](const L& l, const std::string& t, const char* what) {
    long long v = 0;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size())
      throw ParseError(path, l.number, std::string(what) + " '" + t + "' is not a whole number");
    return v;
  };
  if (lines.empty()) throw ParseError(path, 0, "empty match file (expected the number of entries)");
  if (lines[0].tok.size() != 1)
    throw ParseError(path, lines[0].number, "expected the number of entries alone on the first line");
  const long long count = integer(lines[0], lines[0].tok[0], "entry count");
  if (count < 0) throw ParseError(path, lines[0].number, "negative entry count " + std::to_string(count));
  if (static_cast<long long>(lines.size()) - 1 != count)
    throw ParseError(
        path, lines[0].number,
        "the file announces " + std::to_string(count) + " entries but has " + std::to_string(lines.size() - 1));
  if (count != joint_count)
    throw ParseError(
        path, lines[0].number,
        "the file matches " + std::to_string(count) + " joints but the skeleton has " + std::to_string(joint_count));
  std::vector<int> jv(joint_count, -1);
  std::vector<int> line_of(joint_count, 0);
  for (size_t k = 1; k < lines.size(); ++k) {
    const L& l = lines[k];
    if (l.tok.size() != 2)
      throw ParseError(path, l.number,
                       "expected 'jointIndex vertexIndex', found " + std::to_string(l.tok.size()) + " field(s)");
    const long long j = integer(l, l.tok[0], "joint index");
    const long long v = integer(l, l.tok[1], "vertex index");
    if (j < 0 || j >= joint_count)
      throw ParseError(path, l.number,
                       "joint index " + std::to_string(j) + " is out of range (the skeleton has " +
                           std::to_string(joint_count) + " joints)");
    if (v < 0 || v >= vertex_count)
      throw ParseError(path, l.number,
                       "vertex index " + std::to_string(v) + " is out of range (the pseudo mesh has " +
                           std::to_string(vertex_count) + " vertices)");
    if (jv[j] >= 0)
      throw ParseError(
          path, l.number,
          "joint " + std::to_string(j) + " is matched twice (also on line " + std::to_string(line_of[j]) + ")");
    jv[j] = static_cast<int>(v);
    line_of[j] = l.number;
  }
  return jv;  // count == joint_count and no joint twice: every joint is matched
}

PseudoMesh read_pseudo_mesh(const std::string& off_path, const std::string& match_path, const Skeleton& skeleton) {
  PseudoMesh pm;
  pm.mesh = read_mesh(off_path);
  pm.joint_vertex = read_match_file(match_path, skeleton.joint_count(), pm.mesh.vertex_count());
  assign_pseudo_mesh_bones(pm, skeleton);
  return pm;
}

void write_pseudo_mesh(const std::string& off_path, const std::string& match_path, const PseudoMesh& pm) {
  validate_mesh(pm.mesh, "pseudo mesh");
  for (size_t j = 0; j < pm.joint_vertex.size(); ++j)
    if (pm.joint_vertex[j] < 0 || pm.joint_vertex[j] >= pm.mesh.vertex_count())
      throw InvalidInput("pseudo mesh: joint " + std::to_string(j) + " maps to vertex " +
                         std::to_string(pm.joint_vertex[j]) + ", which does not exist");
  std::string match = std::to_string(pm.joint_vertex.size()) + "\n";
  for (size_t j = 0; j < pm.joint_vertex.size(); ++j)
    match += std::to_string(j) + " " + std::to_string(pm.joint_vertex[j]) + "\n";
  write_mesh(off_path, pm.mesh);
  detail::write_text_file_atomically(match_path, match);
}

}  // namespace zoo
