#include "zoo/intrinsic_delaunay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "zoo/cotangent.h"

namespace zoo {
namespace {

/// Cotangent of the angle opposite side a in a triangle with sides a, b, c: (b² + c² − a²) / (4 · area),
/// with the area from Kahan's stable Heron formula and sin bounded below as in cotangent.cpp (|cot| ≤ kMaxCot).
double cot_from_lengths(double a, double b, double c) {
  if (!(b > 0) || !(c > 0)) return 0.0;
  double s[3] = {a, b, c};
  std::sort(s, s + 3, [](double x, double y) { return x > y; });  // s0 ≥ s1 ≥ s2
  const double x = (s[0] + (s[1] + s[2])) * (s[2] - (s[0] - s[1])) * (s[2] + (s[0] - s[1])) * (s[0] + (s[1] - s[2]));
  const double area = 0.25 * std::sqrt(std::max(x, 0.0));
  const double sin_min = b * c / kMaxCot;  // 2 · area = b c sin
  return std::clamp((b * b + c * c - a * a) / (2.0 * std::max(2.0 * area, sin_min)), -kMaxCot, kMaxCot);
}

struct Corner {
  int t = -1, k = 0;
};

}  // namespace

CornerMatrix corner_cotangents_from_lengths(const CornerMatrix& length) {
  CornerMatrix C(length.rows(), 3);
  for (Eigen::Index f = 0; f < length.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      C(f, k) = cot_from_lengths(length(f, k), length(f, (k + 1) % 3), length(f, (k + 2) % 3));
  return C;
}

IntrinsicTriangulation intrinsic_delaunay(const Points& V, const Triangles& Fin) {
  const int nf = static_cast<int>(Fin.rows());
  IntrinsicTriangulation out;
  out.F = Fin;
  out.length.resize(nf, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) out.length(f, k) = (V.row(Fin(f, (k + 1) % 3)) - V.row(Fin(f, (k + 2) % 3))).norm();
  Triangles& F = out.F;
  CornerMatrix& l = out.length;

  // twin[3 t + k]: the corner across the edge opposite corner k of t, when the edge has exactly two
  // triangles that run along it in opposite directions; otherwise none (the edge is never flipped).
  std::vector<Corner> twin(static_cast<size_t>(nf) * 3);
  {
    struct HalfEdge {
      int a, b, t, k;  // a < b; direction: from F(t, k+1) to F(t, k+2)
    };
    std::vector<HalfEdge> h;
    h.reserve(twin.size());
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
        h.push_back({std::min(i, j), std::max(i, j), f, k});
      }
    std::sort(h.begin(), h.end(), [](const HalfEdge& x, const HalfEdge& y) {
      return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.t < y.t;
    });
    for (size_t s = 0; s < h.size();) {
      size_t e = s + 1;
      while (e < h.size() && h[e].a == h[s].a && h[e].b == h[s].b) ++e;
      if (e - s == 2 && h[s].a != h[s].b) {
        const HalfEdge &x = h[s], &y = h[s + 1];
        if (F(x.t, (x.k + 1) % 3) == F(y.t, (y.k + 2) % 3) && x.t != y.t) {  // opposite directions
          twin[3 * x.t + x.k] = {y.t, y.k};
          twin[3 * y.t + y.k] = {x.t, x.k};
        }
      }
      s = e;
    }
  }
  auto cot_at = [&](int t, int k) { return cot_from_lengths(l(t, k), l(t, (k + 1) % 3), l(t, (k + 2) % 3)); };
  auto weight = [&](int t, int k) {
    const Corner o = twin[3 * t + k];
    return cot_at(t, k) + cot_at(o.t, o.k);
  };
  // Every flippable edge once on the stack (by one of its corners).
  std::vector<Corner> stack;
  std::vector<char> queued(twin.size(), 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (twin[3 * f + k].t >= 0) stack.push_back({f, k}), queued[3 * f + k] = 1;
  const long max_flips = 64L * static_cast<long>(stack.size()) / 2 + 64;
  auto push = [&](Corner c) {
    if (c.t >= 0 && twin[3 * c.t + c.k].t >= 0 && !queued[3 * c.t + c.k]) stack.push_back(c), queued[3 * c.t + c.k] = 1;
  };
  while (!stack.empty() && out.flips < max_flips) {
    const Corner c = stack.back();
    stack.pop_back();
    queued[3 * c.t + c.k] = 0;
    const Corner o = twin[3 * c.t + c.k];
    if (o.t < 0) continue;
    queued[3 * o.t + o.k] = 0;
    // Relative tolerance: a nearly cocircular quad is left alone (no flip cycles from rounding).
    if (weight(c.t, c.k) >= -1e-12) continue;
    const int t = c.t, k = c.k, u = o.t, m = o.k;
    const int a = F(t, k), b = F(t, (k + 1) % 3), cc = F(t, (k + 2) % 3), d = F(u, m);
    if (a == d) continue;  // the new edge would be a loop
    const double l_bc = l(t, k), l_ca = l(t, (k + 1) % 3), l_ab = l(t, (k + 2) % 3);
    const double l_bd = l(u, (m + 1) % 3), l_dc = l(u, (m + 2) % 3);
    // Unfold: b = (0, 0), c = (l_bc, 0), a above, d below.
    const double ax = (l_ab * l_ab - l_ca * l_ca + l_bc * l_bc) / (2 * l_bc);
    const double ay = std::sqrt(std::max(l_ab * l_ab - ax * ax, 0.0));
    const double dx = (l_bd * l_bd - l_dc * l_dc + l_bc * l_bc) / (2 * l_bc);
    const double dy = -std::sqrt(std::max(l_bd * l_bd - dx * dx, 0.0));
    const double l_ad = std::hypot(ax - dx, ay - dy);
    if (!(l_ad > 0) || !std::isfinite(l_ad)) continue;
    // The new triangles (a, b, d) and (a, d, c) must be proper: the quad a b d c is convex.
    auto proper = [](double x, double y, double z) { return x < y + z && y < x + z && z < x + y; };
    if (!proper(l_ab, l_bd, l_ad) || !proper(l_ad, l_dc, l_ca)) continue;
    const Corner tw_ab = twin[3 * t + (k + 2) % 3], tw_ca = twin[3 * t + (k + 1) % 3];
    const Corner tw_bd = twin[3 * u + (m + 1) % 3], tw_dc = twin[3 * u + (m + 2) % 3];
    // t ← (a, b, d): opposite a: bd, opposite b: da (new), opposite d: ab.
    F.row(t) << a, b, d;
    l.row(t) << l_bd, l_ad, l_ab;
    // u ← (a, d, c): opposite a: dc, opposite d: ca, opposite c: ad (new).
    F.row(u) << a, d, cc;
    l.row(u) << l_dc, l_ca, l_ad;
    auto link = [&](Corner x, Corner y) {
      twin[3 * x.t + x.k] = y;
      if (y.t >= 0) twin[3 * y.t + y.k] = x;
    };
    for (int q = 0; q < 3; ++q) queued[3 * t + q] = queued[3 * u + q] = 0;
    link({t, 0}, tw_bd);
    link({t, 2}, tw_ab);
    link({t, 1}, {u, 2});
    link({u, 0}, tw_dc);
    link({u, 1}, tw_ca);
    ++out.flips;
    for (Corner x : {Corner{t, 0}, Corner{t, 2}, Corner{u, 0}, Corner{u, 1}}) push(x);
  }
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const Corner o = twin[3 * f + k];
      if (o.t >= 0 && (o.t > f || (o.t == f && o.k > k)) && weight(f, k) < -1e-12) ++out.non_delaunay_edges;
    }
  return out;
}

}  // namespace zoo
