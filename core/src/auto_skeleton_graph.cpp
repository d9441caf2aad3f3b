// The automatic skeleton's tree analysis and body-plan search (auto_skeleton_graph.h).
#include "auto_skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace zoo::detail {
namespace {

int find_root(std::vector<int>& parent, int x) {
  while (parent[static_cast<size_t>(x)] != x)
    x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
  return x;
}

Vec3 node(const SkeletonTree& t, int i) { return t.nodes.row(i).transpose(); }

// The farthest node from `start` (by arc length) not passing through `blocked`; the path start → it.
std::vector<int> farthest_path(const SkeletonTree& t, int start, const std::vector<char>& blocked) {
  const int n = t.node_count();
  std::vector<double> dist(static_cast<size_t>(n), -1);
  std::vector<int> prev(static_cast<size_t>(n), -1);
  std::vector<int> stack{start};
  dist[static_cast<size_t>(start)] = 0;
  int best = start;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    if (dist[static_cast<size_t>(v)] > dist[static_cast<size_t>(best)]) best = v;
    for (int w : t.adj[static_cast<size_t>(v)]) {
      if (dist[static_cast<size_t>(w)] >= 0 || blocked[static_cast<size_t>(w)]) continue;
      dist[static_cast<size_t>(w)] = dist[static_cast<size_t>(v)] + (node(t, w) - node(t, v)).norm();
      prev[static_cast<size_t>(w)] = v;
      stack.push_back(w);
    }
  }
  std::vector<int> path;
  for (int v = best; v >= 0; v = prev[static_cast<size_t>(v)]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

std::vector<int> SkeletonTree::path(int a, int b) const {
  const int n = node_count();
  std::vector<int> prev(static_cast<size_t>(n), -2);
  std::vector<int> queue{a};
  prev[static_cast<size_t>(a)] = -1;
  for (size_t q = 0; q < queue.size() && prev[static_cast<size_t>(b)] == -2; ++q)
    for (int w : adj[static_cast<size_t>(queue[q])])
      if (prev[static_cast<size_t>(w)] == -2) prev[static_cast<size_t>(w)] = queue[q], queue.push_back(w);
  std::vector<int> out;
  if (prev[static_cast<size_t>(b)] == -2) return out;
  for (int v = b; v >= 0; v = prev[static_cast<size_t>(v)]) out.push_back(v);
  std::reverse(out.begin(), out.end());
  return out;
}

double SkeletonTree::length(const std::vector<int>& p) const {
  double L = 0;
  for (size_t i = 1; i < p.size(); ++i) L += (node(*this, p[i]) - node(*this, p[i - 1])).norm();
  return L;
}

SkeletonTree make_tree(const CurveSkeleton& cs, double spur_factor) {
  const int n = cs.node_count();
  // Maximum spanning forest by thickness (Kruskal, thickest edges first): each cycle loses its thinnest edge,
  // the bridge where two parts touch (a trunk resting on a leg, a tail against a thigh).
  std::vector<std::array<int, 2>> edges = cs.edges;
  auto thick = [&](const std::array<int, 2>& e) {
    return std::min(cs.radius[static_cast<size_t>(e[0])], cs.radius[static_cast<size_t>(e[1])]);
  };
  std::stable_sort(edges.begin(), edges.end(), [&](const auto& a, const auto& b) { return thick(a) > thick(b); });
  std::vector<int> parent(static_cast<size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::vector<int>> adj(static_cast<size_t>(n));
  for (const auto& e : edges) {
    if (e[0] == e[1]) continue;
    const int a = find_root(parent, e[0]), b = find_root(parent, e[1]);
    if (a == b) continue;
    parent[static_cast<size_t>(a)] = b;
    adj[static_cast<size_t>(e[0])].push_back(e[1]);
    adj[static_cast<size_t>(e[1])].push_back(e[0]);
  }
  // The largest piece.
  std::vector<int> count(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i) ++count[static_cast<size_t>(find_root(parent, i))];
  const int big = static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
  std::vector<char> alive(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i) alive[static_cast<size_t>(i)] = find_root(parent, i) == big;

  // Prune short terminal spurs, repeatedly (a pruned spur can leave another one behind).
  auto degree = [&](int v) {
    int d = 0;
    for (int w : adj[static_cast<size_t>(v)]) d += alive[static_cast<size_t>(w)];
    return d;
  };
  for (int round = 0; round < 8; ++round) {
    bool changed = false;
    for (int leaf = 0; leaf < n; ++leaf) {
      if (!alive[static_cast<size_t>(leaf)] || degree(leaf) != 1) continue;
      std::vector<int> walk{leaf};
      double L = 0;
      int prev = -1, cur = leaf;
      while (true) {
        int next = -1;
        for (int w : adj[static_cast<size_t>(cur)])
          if (alive[static_cast<size_t>(w)] && w != prev) next = w;
        if (next < 0) break;
        L += (cs.nodes.row(next) - cs.nodes.row(cur)).norm();
        prev = cur, cur = next;
        if (degree(cur) != 2) break;
        walk.push_back(cur);
      }
      if (degree(cur) >= 3 && L < spur_factor * cs.radius[static_cast<size_t>(cur)]) {
        for (int v : walk) alive[static_cast<size_t>(v)] = 0;
        changed = true;
      }
    }
    if (!changed) break;
  }

  SkeletonTree t;
  std::vector<int> index(static_cast<size_t>(n), -1);
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (alive[static_cast<size_t>(i)]) index[static_cast<size_t>(i)] = m++;
  t.nodes.resize(m, 3);
  t.radius.resize(static_cast<size_t>(m));
  t.adj.resize(static_cast<size_t>(m));
  for (int i = 0; i < n; ++i) {
    const int k = index[static_cast<size_t>(i)];
    if (k < 0) continue;
    t.nodes.row(k) = cs.nodes.row(i);
    t.radius[static_cast<size_t>(k)] = cs.radius[static_cast<size_t>(i)];
    for (int w : adj[static_cast<size_t>(i)])
      if (index[static_cast<size_t>(w)] >= 0) t.adj[static_cast<size_t>(k)].push_back(index[static_cast<size_t>(w)]);
  }
  return t;
}

std::vector<Branch> terminal_branches(const SkeletonTree& t) {
  std::vector<Branch> out;
  for (int leaf = 0; leaf < t.node_count(); ++leaf) {
    if (t.adj[static_cast<size_t>(leaf)].size() != 1) continue;
    Branch b;
    b.nodes.push_back(leaf);
    int prev = -1, cur = leaf;
    while (true) {
      int next = -1;
      for (int w : t.adj[static_cast<size_t>(cur)])
        if (w != prev) next = w;
      if (next < 0) break;
      prev = cur, cur = next;
      b.nodes.push_back(cur);
      if (t.adj[static_cast<size_t>(cur)].size() != 2) break;
    }
    if (t.adj[static_cast<size_t>(cur)].size() < 3) continue;  // a bare path: no junction
    std::reverse(b.nodes.begin(), b.nodes.end());
    b.length = t.length(b.nodes);
    out.push_back(std::move(b));
  }
  return out;
}

bool limb_like(const SkeletonTree& t, const Branch& b, bool stubs) {
  std::vector<double> r;
  for (size_t i = 1; i < b.nodes.size(); ++i) r.push_back(t.radius[static_cast<size_t>(b.nodes[i])]);
  if (r.empty()) return false;
  std::nth_element(r.begin(), r.begin() + static_cast<long>(r.size() / 2), r.end());
  // A stub's reach: the flow pulls a branch's tip back from the surface by about the tip's radius.
  const double reach = b.length + (stubs ? t.radius[static_cast<size_t>(b.nodes.back())] : 0.0);
  return reach >= 2.0 * r[r.size() / 2];
}

std::vector<Branch> limbs_with_toes(const SkeletonTree& t, const std::vector<Branch>& branches, const Vec3& down) {
  std::vector<Branch> out;
  std::vector<std::vector<int>> at(static_cast<size_t>(t.node_count()));
  for (size_t i = 0; i < branches.size(); ++i)
    at[static_cast<size_t>(branches[i].nodes.front())].push_back(static_cast<int>(i));
  for (int j = 0; j < t.node_count(); ++j) {
    const std::vector<int>& toes = at[static_cast<size_t>(j)];
    const int degree = static_cast<int>(t.adj[static_cast<size_t>(j)].size());
    if (toes.empty() || degree - static_cast<int>(toes.size()) != 1) continue;  // one way back to the body only
    int lowest = -1;
    bool all_toes = true;
    for (int b : toes) {
      const Branch& toe = branches[static_cast<size_t>(b)];
      const Vec3 d = node(t, toe.nodes.back()) - node(t, j);
      all_toes = all_toes && !limb_like(t, toe) && d.dot(down) > 0;
      if (lowest < 0 ||
          node(t, toe.nodes.back()).dot(down) > node(t, branches[static_cast<size_t>(lowest)].nodes.back()).dot(down))
        lowest = b;
    }
    if (!all_toes) continue;
    // Walk back from the foot junction to the body (the first node of degree >= 3).
    std::vector<int> leg{j};
    int prev = -1, cur = j;
    for (int w : t.adj[static_cast<size_t>(j)])
      if (std::none_of(toes.begin(), toes.end(), [&](int b) { return branches[static_cast<size_t>(b)].nodes[1] == w; }))
        prev = j, cur = w;
    if (cur == j) continue;
    leg.push_back(cur);
    while (t.adj[static_cast<size_t>(cur)].size() == 2) {
      const int next = t.adj[static_cast<size_t>(cur)][0] == prev ? t.adj[static_cast<size_t>(cur)][1]
                                                                  : t.adj[static_cast<size_t>(cur)][0];
      prev = cur, cur = next;
      leg.push_back(cur);
    }
    if (t.adj[static_cast<size_t>(cur)].size() < 3) continue;
    std::reverse(leg.begin(), leg.end());
    const std::vector<int>& toe = branches[static_cast<size_t>(lowest)].nodes;
    leg.insert(leg.end(), toe.begin() + 1, toe.end());
    Branch b;
    b.nodes = std::move(leg);
    b.length = t.length(b.nodes);
    out.push_back(std::move(b));
  }
  return out;
}

std::optional<BodyPlan> find_body_plan(const SkeletonTree& t, const std::vector<Branch>& terminal,
                                       const SymmetryPlane& plane, const Vec3& down_in, const Vec3& forward_hint,
                                       std::string* why, bool stubs) {
  const Vec3 down = down_in.normalized();
  const Vec3 lo = t.nodes.colwise().minCoeff().transpose(), hi = t.nodes.colwise().maxCoeff().transpose();
  const double D = std::max((hi - lo).norm(), 1e-12);
  const Vec3 centre = 0.5 * (lo + hi);
  // The terminal branches, and each limb that ends in toes as one branch to its lowest toe's tip.
  std::vector<Branch> branches = terminal;
  for (Branch& b : limbs_with_toes(t, terminal, down)) branches.push_back(std::move(b));
  const int nb = static_cast<int>(branches.size());
  if (nb < 4) {
    if (why) *why = "the curve skeleton has " + std::to_string(nb) + " terminal branches, a quadruped needs 4 limbs";
    return std::nullopt;
  }
  std::vector<char> limb(static_cast<size_t>(nb));
  for (int i = 0; i < nb; ++i) limb[static_cast<size_t>(i)] = limb_like(t, branches[static_cast<size_t>(i)], stubs);
  auto mid = [&](const Branch& b) {
    Vec3 m = Vec3::Zero();
    for (int v : b.nodes) m += node(t, v);
    return Vec3(m / static_cast<double>(b.nodes.size()));
  };
  // Symmetric pairs of branches.
  struct Pair {
    int a, b, girdle;
    double score;
  };
  std::vector<Pair> pairs;
  for (int i = 0; i < nb; ++i)
    for (int j = i + 1; j < nb; ++j) {
      if (!limb[static_cast<size_t>(i)] || !limb[static_cast<size_t>(j)]) continue;
      const Branch &A = branches[static_cast<size_t>(i)], &B = branches[static_cast<size_t>(j)];
      const Vec3 ma = mid(A), mb = mid(B);
      const double sa = plane.signed_distance(ma), sb = plane.signed_distance(mb);
      if (sa * sb >= 0) continue;
      // Mirror images lie about as far from the plane on either side: a branch along the midline (a tail
      // reaching the ground, a trunk) is no leg's twin.
      if (std::min(std::abs(sa), std::abs(sb)) < 0.33 * std::max(std::abs(sa), std::abs(sb))) continue;
      const double ratio = A.length / std::max(B.length, 1e-12);
      if (ratio < 0.4 || ratio > 2.5) continue;
      const double err = (plane.reflect(ma) - mb).norm() / D;
      if (err > 0.25) continue;
      // The girdle: the node of the path between the attach nodes nearest the plane.
      const std::vector<int> p = t.path(A.nodes.front(), B.nodes.front());
      if (p.empty()) continue;
      int g = p.front();
      for (int v : p)
        if (std::abs(plane.signed_distance(node(t, v))) < std::abs(plane.signed_distance(node(t, g)))) g = v;
      const Vec3 la = node(t, A.nodes.back()), lb = node(t, B.nodes.back());
      const double depth = 0.5 * ((la - centre).dot(down) + (lb - centre).dot(down)) / D;
      const double length = 0.5 * (A.length + B.length) / D;
      pairs.push_back({i, j, g, depth + 0.5 * length - err});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.score > y.score; });
  // Second chance, for a pose far from symmetric (a turning bull): the four lowest long branches, paired so
  // that each pair's branches attach close together (one girdle each); tried after every symmetric pair.
  {
    double longest = 0;
    for (const Branch& b : branches) longest = std::max(longest, b.length);
    std::vector<int> cand;
    for (int i = 0; i < nb; ++i)
      if (limb[static_cast<size_t>(i)] && branches[static_cast<size_t>(i)].length >= 0.3 * longest) cand.push_back(i);
    auto depth = [&](int i) { return (node(t, branches[static_cast<size_t>(i)].nodes.back()) - centre).dot(down); };
    std::sort(cand.begin(), cand.end(), [&](int a, int b) { return depth(a) > depth(b); });
    if (cand.size() >= 4) {
      const int c[4] = {cand[0], cand[1], cand[2], cand[3]};
      const int pairings[3][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}};
      auto attach_path = [&](int a, int b) {
        return t.path(branches[static_cast<size_t>(a)].nodes.front(), branches[static_cast<size_t>(b)].nodes.front());
      };
      int best_k = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) {
        const int* q = pairings[k];
        const double d = t.length(attach_path(c[q[0]], c[q[1]])) + t.length(attach_path(c[q[2]], c[q[3]]));
        if (d < best_d) best_d = d, best_k = k;
      }
      const int* q = pairings[best_k];
      for (int h = 0; h < 2; ++h) {
        const int a = c[q[2 * h]], b = c[q[2 * h + 1]];
        const std::vector<int> p = attach_path(a, b);
        if (p.empty()) continue;
        pairs.push_back({a, b, p[p.size() / 2], -1e9});
      }
    }
  }
  if (pairs.size() < 2) {
    if (why)
      *why =
          "fewer than two left/right pairs of limbs in the curve skeleton (" + std::to_string(pairs.size()) + " found)";
    return std::nullopt;
  }
  std::optional<BodyPlan> best;
  for (size_t p = 0; p < pairs.size() && !best; ++p)
    for (size_t q = p + 1; q < pairs.size(); ++q) {
      const Pair &P = pairs[p], &Q = pairs[q];
      if (P.a == Q.a || P.a == Q.b || P.b == Q.a || P.b == Q.b) continue;
      if (P.girdle == Q.girdle) continue;
      const std::vector<int> spine = t.path(P.girdle, Q.girdle);
      const double spine_len = t.length(spine);
      if (spine_len < 0.05 * D) continue;
      // A leg must not run through the other girdle.
      bool crosses = false;
      for (const Pair* X : {&P, &Q})
        for (int br : {X->a, X->b}) {
          const int other = X == &P ? Q.girdle : P.girdle;
          const std::vector<int> leg = t.path(X->girdle, branches[static_cast<size_t>(br)].nodes.back());
          if (std::find(leg.begin(), leg.end(), other) != leg.end()) crosses = true;
        }
      if (crosses) continue;
      BodyPlan plan;
      plan.down = down;
      // Excursions off the spine: from each spine node the farthest way that leaves the spine and avoids the
      // four legs' branches. The longest one in each half of the spine is that end's head/neck or tail (the
      // neck may leave the spine in front of where the front legs' stem joins it, the tail behind or before
      // the hind legs' stem).
      std::vector<char> blocked(static_cast<size_t>(t.node_count()), 0);
      for (int v : spine) blocked[static_cast<size_t>(v)] = 1;
      for (const Pair* X : {&P, &Q})
        for (int br : {X->a, X->b}) {
          const std::vector<int>& nodes = branches[static_cast<size_t>(br)].nodes;
          for (size_t i = 1; i < nodes.size(); ++i) blocked[static_cast<size_t>(nodes[i])] = 1;
        }
      struct Excursion {
        std::vector<int> path;
        double length = 0;
        size_t at = 0;  // index into spine
      };
      Excursion exP{{spine.front()}, 0, 0}, exQ{{spine.back()}, 0, spine.size() - 1};
      double arc = 0;
      for (size_t i = 0; i < spine.size(); ++i) {
        if (i > 0) arc += (node(t, spine[i]) - node(t, spine[i - 1])).norm();
        blocked[static_cast<size_t>(spine[i])] = 0;
        std::vector<int> path = farthest_path(t, spine[i], blocked);
        blocked[static_cast<size_t>(spine[i])] = 1;
        const double L = t.length(path);
        if (L < t.radius[static_cast<size_t>(spine[i])]) continue;  // a bump, not a neck or a tail
        Excursion& e = arc <= 0.5 * spine_len ? exP : exQ;
        if (L > e.length) e = {std::move(path), L, i};
      }
      // Head end: the forward hint, else the thicker distal part and more side branches.
      auto head_score = [&](const std::vector<int>& ext, int& side_branches) {
        const int base = ext.front();
        // The median radius of the distal half (a head ends a neck in a blob; a tail tapers). The median, not
        // the maximum: the radius of single nodes is noisy, most of all at a branch's tip, where few surface
        // vertices collapse onto each node.
        const double half = 0.5 * t.length(ext);
        std::vector<double> distal;
        double arc_v = 0;
        for (size_t i = 0; i < ext.size(); ++i) {
          if (i > 0) arc_v += (node(t, ext[i]) - node(t, ext[i - 1])).norm();
          if (arc_v >= half) distal.push_back(t.radius[static_cast<size_t>(ext[i])]);
        }
        double r = 0;  // no excursion at all (just the girdle): no head there
        if (ext.size() >= 2 && !distal.empty()) {
          std::nth_element(distal.begin(), distal.begin() + static_cast<long>(distal.size() / 2), distal.end());
          r = distal[distal.size() / 2];
        }
        // Side branches (ears, horns): terminal branches leaving the end's path, not the four legs (a hind leg
        // may leave the tail's path just behind the girdle).
        side_branches = 0;
        for (int i = 0; i < nb; ++i) {
          if (i == P.a || i == P.b || i == Q.a || i == Q.b) continue;
          const Branch& b = branches[static_cast<size_t>(i)];
          if (b.nodes.front() != base && std::find(ext.begin(), ext.end(), b.nodes.front()) != ext.end() &&
              b.nodes.back() != ext.back())
            ++side_branches;
        }
        return r * (1.0 + 0.5 * side_branches) + 1e-3 * t.length(ext);
      };
      // Feet heights (along up) of a pair, and the tree's height.
      auto lowest_foot = [&](const Pair& X) {
        return std::min(-node(t, branches[static_cast<size_t>(X.a)].nodes.back()).dot(down),
                        -node(t, branches[static_cast<size_t>(X.b)].nodes.back()).dot(down));
      };
      const Eigen::VectorXd heights = t.nodes * (-down);
      const double height = heights.maxCoeff() - heights.minCoeff();
      int sideP = 0, sideQ = 0;
      const double hP = head_score(exP.path, sideP), hQ = head_score(exQ.path, sideQ);
      bool p_front;
      if (forward_hint.norm() > 0) {
        p_front = (node(t, P.girdle) - node(t, Q.girdle)).dot(forward_hint) > 0;
        plan.note = "head end from the given forward direction";
      } else if (const double raised = lowest_foot(P) - lowest_foot(Q); std::abs(raised) > 0.25 * height) {
        // An upright body (a biped, a sitting animal): the limbs whose feet are well off the ground are the
        // front ones (arms), and the head is above them.
        p_front = raised > 0;
        plan.note = "head end: beyond the raised front limbs (an upright body)";
      } else {
        p_front = hP > hQ;
        plan.note = "head end: the thicker end with more side branches (" + std::to_string(p_front ? sideP : sideQ) +
                    " vs " + std::to_string(p_front ? sideQ : sideP) + ")";
      }
      const Pair& front = p_front ? P : Q;
      const Pair& hind = p_front ? Q : P;
      std::vector<int> sub(spine.begin() + static_cast<long>(exP.at), spine.begin() + static_cast<long>(exQ.at) + 1);
      if (sub.size() < 2) sub = spine;
      if (p_front) std::reverse(sub.begin(), sub.end());
      plan.spine = sub;
      plan.hind_girdle = sub.front();
      plan.front_girdle = sub.back();
      plan.head = p_front ? exP.path : exQ.path;
      plan.tail = p_front ? exQ.path : exP.path;
      // Forward: along the spine where it is horizontal, else where the limbs reach (an upright body).
      const Vec3 up = -down;
      Vec3 axis = plane.normal.cross(up);
      if (axis.norm() < 1e-6) axis = (node(t, plan.front_girdle) - node(t, plan.hind_girdle));
      axis -= axis.dot(up) * up;
      axis.normalize();
      const double along = (node(t, plan.front_girdle) - node(t, plan.hind_girdle)).dot(axis);
      double reach = 0;
      for (const Pair* X : {&P, &Q})
        for (int br : {X->a, X->b})
          reach += (node(t, branches[static_cast<size_t>(br)].nodes.back()) - node(t, X->girdle)).dot(axis);
      if (forward_hint.norm() > 0) {
        if (axis.dot(forward_hint) < 0) axis = -axis;
      } else if (std::abs(along) > 0.3 * spine_len) {
        if (along < 0) axis = -axis;
      } else if (reach < 0) {
        axis = -axis;
      }
      plan.forward = axis;
      const Vec3 left = up.cross(axis);
      double cos_sum = 0;
      int k = 0;
      for (const Pair* X : {&hind, &front}) {
        const Branch &A = branches[static_cast<size_t>(X->a)], &B = branches[static_cast<size_t>(X->b)];
        const bool a_left = (mid(A) - plane.point).dot(left) > (mid(B) - plane.point).dot(left);
        for (int s = 0; s < 2; ++s) {
          const Branch& br = (s == 0) == a_left ? A : B;  // s = 0: left
          Leg& leg = plan.legs[k++];
          leg.left = s == 0;
          const int girdle = X == &hind ? plan.hind_girdle : plan.front_girdle;
          leg.path.nodes = t.path(girdle, br.nodes.back());
          leg.path.length = t.length(leg.path.nodes);
          leg.stem = t.length(t.path(girdle, br.nodes.front()));
          leg.stub = stubs;  // legs of one animal are alike: all four ends as stubs
          const Vec3 d = node(t, br.nodes.back()) - node(t, X->girdle);
          cos_sum += d.norm() > 0 ? d.normalized().dot(down) : 0;
        }
      }
      // Legs are long: limbs much shorter than half the spine (ears taken for legs with a wrong down) score less.
      double leg_len = 0;
      for (const Leg& leg : plan.legs) leg_len += (leg.path.length - leg.stem) / 4;
      plan.score = cos_sum / 4 * std::min(1.0, leg_len / std::max(0.5 * t.length(plan.spine), 1e-12));
      // Side branches of the head path (ears, horns, antlers): terminal branches whose attach node is within
      // twice the local radius of the head path (through the tree), beyond the path's first node.
      {
        const int n = t.node_count();
        std::vector<double> dist(static_cast<size_t>(n), -1);
        std::vector<int> source(static_cast<size_t>(n), -1), queue;
        for (size_t i = 1; i < plan.head.size(); ++i) {
          dist[static_cast<size_t>(plan.head[i])] = 0;
          source[static_cast<size_t>(plan.head[i])] = plan.head[i];
          queue.push_back(plan.head[i]);
        }
        if (!plan.head.empty()) dist[static_cast<size_t>(plan.head.front())] = 0;  // not through the girdle
        for (size_t qi = 0; qi < queue.size(); ++qi) {
          const int v = queue[qi];
          for (int w : t.adj[static_cast<size_t>(v)]) {
            if (dist[static_cast<size_t>(w)] >= 0) continue;
            dist[static_cast<size_t>(w)] = dist[static_cast<size_t>(v)] + (node(t, w) - node(t, v)).norm();
            source[static_cast<size_t>(w)] = source[static_cast<size_t>(v)];
            queue.push_back(w);
          }
        }
        for (int i = 0; i < nb; ++i) {
          if (i == P.a || i == P.b || i == Q.a || i == Q.b) continue;
          const Branch& b = branches[static_cast<size_t>(i)];
          if (std::find(plan.head.begin(), plan.head.end(), b.nodes.back()) != plan.head.end()) continue;
          const int at = b.nodes.front();
          const int src = source[static_cast<size_t>(at)];
          if (src < 0 || dist[static_cast<size_t>(at)] > 2.0 * t.radius[static_cast<size_t>(src)]) continue;
          Branch side = b;
          if (at != src) {  // start the branch on the head path
            std::vector<int> link = t.path(src, at);
            link.pop_back();
            side.nodes.insert(side.nodes.begin(), link.begin(), link.end());
            side.length = t.length(side.nodes);
          }
          plan.head_branches.push_back(std::move(side));
        }
      }
      best = std::move(plan);
      break;
    }
  if (!best && why) *why = "no two left/right limb pairs on two different places of one spine";
  return best;
}

}  // namespace zoo::detail
