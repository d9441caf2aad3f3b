// Body plan of a quadruped skeleton (see skeleton_anatomy.h and docs/gaits.md).
#include "zoo/skeleton_anatomy.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include "zoo/error.h"

namespace zoo {

const char* leg_short_name(LegId leg) {
  static const char* names[] = {"LH", "LF", "RH", "RF"};
  return names[static_cast<int>(leg)];
}

const char* leg_long_name(LegId leg) {
  static const char* names[] = {"left hind", "left fore", "right hind", "right fore"};
  return names[static_cast<int>(leg)];
}

Vec3 up_direction(UpAxis up) { return up_vector(up); }

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_sep(char c) { return c == '.' || c == '_' || c == '-' || c == ' '; }

std::string strip_base(std::string s) {
  // Trailing digits and separators ("spine.001" -> "spine"), leading separators.
  while (!s.empty() && (std::isdigit(static_cast<unsigned char>(s.back())) || is_sep(s.back()))) s.pop_back();
  size_t b = 0;
  while (b < s.size() && is_sep(s[b])) ++b;
  return lower(s.substr(b));
}

bool contains_any(const std::string& s, std::initializer_list<const char*> tokens) {
  for (const char* t : tokens)
    if (s.find(t) != std::string::npos) return true;
  return false;
}

// +1 fore, -1 hind, 0 neither (by the name's base).
int limb_vote(const std::string& base) {
  if (contains_any(base, {"shoulder", "scapula", "clavicle", "arm", "elbow", "wrist", "hand", "finger", "fore", "front",
                          "carp"}))
    return 1;
  if (contains_any(base, {"pelvis", "hip", "thigh", "shin", "calf", "knee", "hock", "foot", "toe", "hind", "leg",
                          "femur", "tibia", "tars"}))
    return -1;
  return 0;
}

bool head_token(const std::string& base) {
  return contains_any(base, {"head", "neck", "skull", "jaw", "snout", "nose", "ear", "eye", "trunk", "horn", "beak",
                             "muzzle", "mouth", "frill", "antler"});
}
bool tail_token(const std::string& base) { return base.find("tail") != std::string::npos; }

struct Tree {
  const Skeleton& s;
  std::vector<int> depth;
  explicit Tree(const Skeleton& sk) : s(sk), depth(static_cast<size_t>(sk.joint_count()), 0) {
    for (int j : sk.topological_order())
      if (sk.joint(j).parent >= 0) depth[static_cast<size_t>(j)] = depth[static_cast<size_t>(sk.joint(j).parent)] + 1;
  }
  int parent(int j) const { return s.joint(j).parent; }
  std::vector<int> neighbours(int j) const {
    std::vector<int> n = s.children(j);
    if (parent(j) >= 0) n.push_back(parent(j));
    return n;
  }
  int lca(int a, int b) const {
    while (depth[static_cast<size_t>(a)] > depth[static_cast<size_t>(b)]) a = parent(a);
    while (depth[static_cast<size_t>(b)] > depth[static_cast<size_t>(a)]) b = parent(b);
    while (a != b) a = parent(a), b = parent(b);
    return a;
  }
  /// Joints on the tree path a ... b, both included.
  std::vector<int> path(int a, int b) const {
    const int c = lca(a, b);
    std::vector<int> up, down;
    for (int j = a; j != c; j = parent(j)) up.push_back(j);
    for (int j = b; j != c; j = parent(j)) down.push_back(j);
    up.push_back(c);
    up.insert(up.end(), down.rbegin(), down.rend());
    return up;
  }
  /// Joints reachable from `start` without passing through `from`.
  std::vector<int> flood(int start, int from) const {
    std::vector<int> out, stack{start};
    std::set<int> seen{from, start};
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      out.push_back(j);
      for (int n : neighbours(j))
        if (seen.insert(n).second) stack.push_back(n);
    }
    return out;
  }
};

struct Chain {
  std::vector<int> joints;  // start ... leaf
  double length = 0;
  char side = 0;  // from names
  int limb = 0;   // +1 fore, -1 hind (names)
};

Vec3 horizontal(const Vec3& v, const Vec3& up) { return v - up * v.dot(up); }

std::string chain_label(const Skeleton& s, const Chain& c) {
  return "'" + s.joint(c.joints.front()).name + "' ... '" + s.joint(c.joints.back()).name + "'";
}

/// Mean position of a chain's joints.
Vec3 chain_mean(const Skeleton& s, const std::vector<int>& joints) {
  Vec3 m = Vec3::Zero();
  for (int j : joints) m += s.joint(j).position;
  return m / static_cast<double>(joints.size());
}

}  // namespace

std::pair<char, std::string> split_side(const std::string& name) {
  const std::string l = lower(name);
  auto strip = [&](size_t b, size_t e) { return strip_base(name.substr(b, e - b)); };
  // Trailing digits may follow the side ("hand.L.001"): look at the name without them.
  size_t end = l.size();
  while (end > 0 && (std::isdigit(static_cast<unsigned char>(l[end - 1])) || (end < l.size() && l[end - 1] == '.')))
    --end;
  const std::string core = l.substr(0, end);
  for (const char* word : {"left", "right"}) {
    const size_t n = std::string(word).size();
    const char side = word[0] == 'l' ? 'L' : 'R';
    if (core.size() > n && core.compare(core.size() - n, n, word) == 0) return {side, strip(0, core.size() - n)};
    if (core.size() > n && core.compare(0, n, word) == 0) return {side, strip(n, name.size())};
  }
  if (core.size() >= 3 && is_sep(core[core.size() - 2]) && (core.back() == 'l' || core.back() == 'r'))
    return {core.back() == 'l' ? 'L' : 'R', strip(0, core.size() - 2)};
  if (core.size() >= 3 && (core[0] == 'l' || core[0] == 'r') && (core[1] == '_' || core[1] == '.'))
    return {core[0] == 'l' ? 'L' : 'R', strip(2, name.size())};
  return {0, strip_base(name)};
}

BodyPlan identify_body_plan(const Skeleton& s, const Vec3& up_in) {
  if (!up_in.allFinite() || up_in.norm() < 1e-12)
    throw InvalidInput("body plan: the up direction is zero or not finite");
  if (s.empty()) throw InvalidInput("body plan: the skeleton has no joint");
  const Vec3 up = up_in.normalized();
  const Tree tree(s);
  const double scale = std::max(s.scale(), 1e-12);
  auto pos = [&](int j) -> const Vec3& { return s.joint(j).position; };
  auto height = [&](int j) { return pos(j).dot(up); };
  BodyPlan plan;
  plan.up = up;

  // 1. Leaf chains.
  std::vector<Chain> chains;
  for (int j = 0; j < s.joint_count(); ++j) {
    if (!s.children(j).empty()) continue;
    Chain c;
    int k = j;
    while (k >= 0 && tree.parent(k) >= 0 && s.children(tree.parent(k)).size() == 1 &&
           tree.parent(tree.parent(k)) >= 0) {
      c.joints.push_back(k);
      k = tree.parent(k);
    }
    if (k < 0 || tree.parent(k) < 0) continue;  // the skeleton is a single chain from the root
    c.joints.push_back(k);
    std::reverse(c.joints.begin(), c.joints.end());
    if (c.joints.size() < 2) continue;
    for (size_t i = 1; i < c.joints.size(); ++i) c.length += (pos(c.joints[i]) - pos(c.joints[i - 1])).norm();
    int left = 0, right = 0, limb = 0;
    for (int i : c.joints) {
      const auto [side, base] = split_side(s.joint(i).name);
      left += side == 'L';
      right += side == 'R';
      limb += limb_vote(base);
    }
    c.side = left > right ? 'L' : right > left ? 'R' : 0;
    c.limb = limb > 0 ? 1 : limb < 0 ? -1 : 0;
    chains.push_back(std::move(c));
  }
  if (chains.size() < 4) {
    std::string found;
    for (const Chain& c : chains) found += (found.empty() ? "" : ", ") + chain_label(s, c);
    throw InvalidInput("body plan: found " + std::to_string(chains.size()) +
                       " leg candidate(s) (chains of at least two joints from a branching joint to a foot)" +
                       (found.empty() ? "" : ": " + found) + "; a quadruped needs four legs");
  }

  // Pairing cost of two chains as mirror images of each other (0 = perfect), and of two pairs.
  auto pair_cost = [&](const Chain& a, const Chain& b) {
    const Vec3 ra = pos(a.joints.front()), rb = pos(b.joints.front());
    const Vec3 ea = pos(a.joints.back()), eb = pos(b.joints.back());
    const Vec3 w = horizontal(ra - rb, up) + horizontal(ea - eb, up);
    if (w.norm() < 0.02 * scale) return std::numeric_limits<double>::infinity();  // not apart: no mirror pair
    const Vec3 n = w.normalized();
    double c = std::abs(a.length - b.length) / std::max(a.length + b.length, 1e-12);
    c += std::abs(height(a.joints.back()) - height(b.joints.back())) / scale;
    c += std::abs(((ea + eb) / 2 - (ra + rb) / 2).dot(n)) / scale;  // ends mirror across the roots' mid-plane
    // Members should branch off the same joint (or near each other): a strong preference.
    const int pa = tree.parent(a.joints.front()), pb = tree.parent(b.joints.front());
    c += 0.5 * static_cast<double>(tree.path(pa, pb).size() - 1);
    return c;
  };
  auto two_pair_cost = [&](const Chain& a, const Chain& b, const Chain& c, const Chain& d) {
    const double c1 = pair_cost(a, b), c2 = pair_cost(c, d);
    if (!std::isfinite(c1) || !std::isfinite(c2)) return std::numeric_limits<double>::infinity();
    Vec3 n1 = horizontal(pos(a.joints.front()) - pos(b.joints.front()), up);
    Vec3 n2 = horizontal(pos(c.joints.front()) - pos(d.joints.front()), up);
    if (n1.norm() < 1e-12 || n2.norm() < 1e-12) return std::numeric_limits<double>::infinity();
    n1.normalize();
    n2.normalize();
    if (n1.dot(n2) < 0) n2 = -n2;
    const Vec3 n = (n1 + n2).normalized();
    const Vec3 m1 = (pos(a.joints.front()) + pos(b.joints.front())) / 2;
    const Vec3 m2 = (pos(c.joints.front()) + pos(d.joints.front())) / 2;
    double cost = c1 + c2 + (1 - n1.dot(n2)) + std::abs((m1 - m2).dot(n)) / scale;
    // The two pairs must not be the same place (a pair of pairs side by side is one wide pair).
    if (horizontal(m1 - m2, up).norm() + std::abs((m1 - m2).dot(up)) < 0.02 * scale)
      return std::numeric_limits<double>::infinity();
    return cost;
  };

  // 2. Legs by name, else geometrically.
  std::array<int, 4> pick{-1, -1, -1, -1};  // pair A = pick[0], pick[1]; pair B = pick[2], pick[3]
  int fore_by_name = -1;                    // 0: pair A is fore, 1: pair B, -1: unknown
  {
    std::vector<int> fore, hind;
    for (size_t i = 0; i < chains.size(); ++i) {
      if (chains[i].limb > 0) fore.push_back(static_cast<int>(i));
      if (chains[i].limb < 0) hind.push_back(static_cast<int>(i));
    }
    if (fore.size() == 2 && hind.size() == 2 &&
        std::isfinite(two_pair_cost(chains[static_cast<size_t>(hind[0])], chains[static_cast<size_t>(hind[1])],
                                    chains[static_cast<size_t>(fore[0])], chains[static_cast<size_t>(fore[1])]))) {
      pick = {hind[0], hind[1], fore[0], fore[1]};
      fore_by_name = 1;
      plan.legs_from_names = true;
    } else if (fore.size() + hind.size() > 0) {
      plan.notes.push_back("the joint names mark " + std::to_string(fore.size()) + " fore and " +
                           std::to_string(hind.size()) +
                           " hind leg chains (not two of each): legs found from the geometry instead");
    }
  }
  if (pick[0] < 0) {
    std::vector<int> order(chains.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return height(chains[static_cast<size_t>(a)].joints.back()) <
             height(chains[static_cast<size_t>(b)].joints.back());
    });
    order.resize(std::min<size_t>(order.size(), 8));
    const double ground = height(chains[static_cast<size_t>(order.front())].joints.back());
    double best = std::numeric_limits<double>::infinity();
    const int n = static_cast<int>(order.size());
    for (int i0 = 0; i0 < n; ++i0)
      for (int i1 = i0 + 1; i1 < n; ++i1)
        for (int i2 = i1 + 1; i2 < n; ++i2)
          for (int i3 = i2 + 1; i3 < n; ++i3) {
            const std::array<int, 4> q{order[static_cast<size_t>(i0)], order[static_cast<size_t>(i1)],
                                       order[static_cast<size_t>(i2)], order[static_cast<size_t>(i3)]};
            double lift = 0;
            for (int k : q) lift += (height(chains[static_cast<size_t>(k)].joints.back()) - ground) / scale;
            for (const auto& pr :
                 {std::array<int, 4>{0, 1, 2, 3}, std::array<int, 4>{0, 2, 1, 3}, std::array<int, 4>{0, 3, 1, 2}}) {
              const auto& c = [&](int k) -> const Chain& {
                return chains[static_cast<size_t>(q[static_cast<size_t>(pr[static_cast<size_t>(k)])])];
              };
              const double cost = two_pair_cost(c(0), c(1), c(2), c(3)) + lift;
              if (cost < best) {
                best = cost;
                for (int k = 0; k < 4; ++k)
                  pick[static_cast<size_t>(k)] = q[static_cast<size_t>(pr[static_cast<size_t>(k)])];
              }
            }
          }
    if (!std::isfinite(best)) {
      std::string found;
      for (int k : order) found += (found.empty() ? "" : ", ") + chain_label(s, chains[static_cast<size_t>(k)]);
      throw InvalidInput("body plan: no two left/right symmetric pairs of legs among the lowest chains (" + found +
                         "): is this a quadruped, and is the up direction right?");
    }
  }
  const Chain* pairs[2][2] = {{&chains[static_cast<size_t>(pick[0])], &chains[static_cast<size_t>(pick[1])]},
                              {&chains[static_cast<size_t>(pick[2])], &chains[static_cast<size_t>(pick[3])]}};

  // 3. Girdles, spine, end subtrees.
  int girdle[2];
  for (int p = 0; p < 2; ++p)
    girdle[p] = tree.lca(tree.parent(pairs[p][0]->joints.front()), tree.parent(pairs[p][1]->joints.front()));
  if (girdle[0] == girdle[1]) {
    // Both pairs branch off one joint: no spine between them. Keep going with that joint as both girdles.
    plan.notes.push_back("both leg pairs branch off joint '" + s.joint(girdle[0]).name + "' (no spine between them)");
  }
  std::set<int> leg_joints;
  for (auto& pr : pairs)
    for (const Chain* c : pr) leg_joints.insert(c->joints.begin(), c->joints.end());
  const std::vector<int> spine = tree.path(girdle[0], girdle[1]);
  std::vector<int> end_subtree[2];
  for (int p = 0; p < 2; ++p) {
    const int g = girdle[p];
    const int toward = spine.size() > 1 ? (p == 0 ? spine[1] : spine[spine.size() - 2]) : -1;
    for (int nb : tree.neighbours(g)) {
      if (nb == toward) continue;
      std::vector<int> sub = tree.flood(nb, g);
      if (std::any_of(sub.begin(), sub.end(), [&](int j) { return leg_joints.count(j) > 0; })) continue;
      // With one girdle for both pairs, the two ends are told apart later; both go to one side here.
      end_subtree[p].insert(end_subtree[p].end(), sub.begin(), sub.end());
    }
  }
  if (girdle[0] == girdle[1]) end_subtree[1].clear();

  // 4. Which pair is fore.
  auto horiz_axis = [&]() { return horizontal(pos(girdle[1]) - pos(girdle[0]), up); };  // A -> B
  int fore_pair = fore_by_name;
  if (fore_pair < 0) {
    // Vote for "pair B is fore".
    double vote = 0;
    int names = 0;
    for (int p = 0; p < 2; ++p)
      for (int j : end_subtree[p]) {
        const std::string base = split_side(s.joint(j).name).second;
        const int sign = p == 1 ? 1 : -1;
        if (head_token(base)) vote += 10 * sign, ++names;
        if (tail_token(base)) vote -= 10 * sign, ++names;
      }
    auto branched = [&](const std::vector<int>& sub) {
      return std::any_of(sub.begin(), sub.end(), [&](int j) { return s.children(j).size() >= 2; });
    };
    vote += (branched(end_subtree[1]) ? 1.0 : 0.0) - (branched(end_subtree[0]) ? 1.0 : 0.0);
    auto top = [&](const std::vector<int>& sub) {
      double h = -std::numeric_limits<double>::infinity();
      for (int j : sub) h = std::max(h, height(j));
      return h;
    };
    if (!end_subtree[0].empty() && !end_subtree[1].empty()) vote += (top(end_subtree[1]) - top(end_subtree[0])) / scale;
    const Vec3 ax = horiz_axis();
    const double span = (pos(girdle[1]) - pos(girdle[0])).norm();
    if (ax.norm() > 1e-12 && span > 0) {
      double toes = 0, total = 0;
      for (auto& pr : pairs)
        for (const Chain* c : pr) {
          const Vec3 d = pos(c->joints.back()) - pos(c->joints[c->joints.size() - 2]);
          toes += d.dot(ax.normalized());
          total += d.norm();
        }
      if (total > 0) vote += 2 * (ax.norm() / span) * toes / total;
    }
    fore_pair = vote >= 0 ? 1 : 0;
    plan.notes.push_back(std::string("front/hind from the geometry") + (names ? " and the head/tail joint names" : "") +
                         ": the legs branching at '" + s.joint(girdle[fore_pair]).name + "' are the fore legs" +
                         (std::abs(vote) < 0.05 ? " (weak evidence: check)" : ""));
  }
  const int hind_pair = 1 - fore_pair;
  plan.hind_girdle = girdle[hind_pair];
  plan.fore_girdle = girdle[fore_pair];
  plan.spine = fore_pair == 1 ? spine : std::vector<int>(spine.rbegin(), spine.rend());

  // Head chain: the deepest path from the fore girdle into its end subtree (the tail likewise).
  auto deepest_path = [&](int g, const std::vector<int>& sub) {
    std::vector<int> best;
    double best_len = -1;
    const std::set<int> in(sub.begin(), sub.end());
    for (int j : sub) {
      if (std::any_of(s.children(j).begin(), s.children(j).end(), [&](int c) { return in.count(c) > 0; })) continue;
      std::vector<int> p = tree.path(g, j);
      if (p.size() < 2) continue;
      bool inside = true;
      for (size_t k = 1; k < p.size(); ++k) inside &= in.count(p[k]) > 0;
      if (!inside) continue;
      double len = 0;
      for (size_t k = 1; k < p.size(); ++k) len += (pos(p[k]) - pos(p[k - 1])).norm();
      if (len > best_len) best_len = len, best = std::vector<int>(p.begin() + 1, p.end());
    }
    return best;
  };
  // With a single girdle the end subtree holds both ends: the one with head names / higher is the head.
  plan.head_chain = deepest_path(plan.fore_girdle, end_subtree[fore_pair]);
  plan.tail_chain = deepest_path(plan.hind_girdle, end_subtree[hind_pair]);
  if (!plan.head_chain.empty()) {
    for (int j : plan.head_chain)
      if (split_side(s.joint(j).name).second == "head" || split_side(s.joint(j).name).second == "skull") plan.head = j;
    if (plan.head < 0)
      for (int j : plan.head_chain)
        if (s.children(j).size() >= 2) {
          plan.head = j;
          break;
        }
    if (plan.head < 0)
      plan.head = plan.head_chain.size() >= 2 ? plan.head_chain[plan.head_chain.size() - 2] : plan.head_chain.back();
  }

  // 5. Forward and left.
  const Vec3 fg = pos(plan.fore_girdle), hg = pos(plan.hind_girdle);
  const Vec3 axis = horizontal(fg - hg, up);
  Vec3 lateral = Vec3::Zero();
  for (auto& pr : pairs) {
    Vec3 w = horizontal(chain_mean(s, pr[0]->joints) - chain_mean(s, pr[1]->joints), up);
    if (lateral.dot(w) < 0) w = -w;
    lateral += w;
  }
  if (axis.norm() >= 0.25 * (fg - hg).norm() && axis.norm() > 1e-9 * scale) {
    plan.forward = axis.normalized();
  } else {
    if (lateral.norm() < 1e-12)
      throw InvalidInput("body plan: the legs of a pair are not side by side (no left-right axis)");
    const Vec3 c = lateral.normalized().cross(up).normalized();
    double vote = (fg - hg).dot(c);
    if (!plan.head_chain.empty()) vote += (pos(plan.head_chain.back()) - fg).dot(c);
    if (!plan.tail_chain.empty()) vote -= (pos(plan.tail_chain.back()) - hg).dot(c);
    for (auto& pr : pairs)
      for (const Chain* ch : pr) vote += (pos(ch->joints.back()) - pos(ch->joints[ch->joints.size() - 2])).dot(c);
    plan.forward = vote >= 0 ? c : Vec3(-c);
    plan.notes.push_back("the girdles are above each other: forward from the head, tail and toes");
  }
  plan.left = up.cross(plan.forward).normalized();

  // 6. Sides, checked against the names.
  for (int p = 0; p < 2; ++p) {
    const bool fore = p == fore_pair;
    const Chain* a = pairs[p][0];
    const Chain* b = pairs[p][1];
    const double sa = (chain_mean(s, a->joints) - chain_mean(s, b->joints)).dot(plan.left);
    if (std::abs(sa) < 1e-9 * scale)
      plan.notes.push_back(std::string("the ") + (fore ? "fore" : "hind") +
                           " legs are not apart left-right; sides assumed");
    const Chain* l = sa >= 0 ? a : b;
    const Chain* r = sa >= 0 ? b : a;
    for (const Chain* c : {l, r}) {
      const bool is_left = c == l;
      if (c->side != 0 && (c->side == 'L') != is_left)
        plan.notes.push_back("leg " + chain_label(s, *c) + " is named " + (c->side == 'L' ? "left" : "right") +
                             " but lies on the animal's " + (is_left ? "left" : "right") +
                             " (up x forward): used as the " + (is_left ? "left " : "right ") +
                             (fore ? "fore" : "hind") + " leg");
      Leg& leg = plan.leg(fore ? (is_left ? LegId::LeftFore : LegId::RightFore)
                               : (is_left ? LegId::LeftHind : LegId::RightHind));
      leg.joints = c->joints;
      leg.fore = fore;
      leg.left = is_left;
      leg.length = c->length;
    }
  }
  return plan;
}

}  // namespace zoo
