#include "zoo/skeleton_edit.h"

#include <algorithm>
#include <cmath>

#include "zoo/error.h"

namespace zoo {

namespace {

// "leg.L" → {"leg", ".L"}; "spine" → {"spine", ""}.
std::pair<std::string, std::string> split_side(std::string_view name) {
  if (has_side_suffix(name))
    return {std::string(name.substr(0, name.size() - 2)), std::string(name.substr(name.size() - 2))};
  return {std::string(name), std::string()};
}

void check_joint(const Skeleton& skeleton, int joint, const char* what) {
  if (joint < 0 || joint >= skeleton.joint_count())
    throw InvalidInput(std::string(what) + ": joint " + std::to_string(joint) + " does not exist (the skeleton has " +
                       std::to_string(skeleton.joint_count()) + " joints)");
}

void check_position(const Vec3& p, const char* what) {
  if (!p.allFinite()) throw InvalidInput(std::string(what) + ": the position is not finite");
}

char side_of(std::string_view name) {
  if (!has_side_suffix(name)) return 0;
  const char c = name.back();
  return (c == 'L' || c == 'l') ? 'L' : 'R';
}

}  // namespace

std::string unique_joint_name(const Skeleton* skeleton, std::string_view base) {
  std::string b(base);
  if (b.empty() || b.find_first_of(" \t\r\n") != std::string::npos) b = "joint";
  if (!skeleton || skeleton->find(b) < 0) return b;
  const auto [stem, side] = split_side(b);
  for (int k = 2;; ++k) {
    std::string n = stem + "." + std::to_string(k) + side;
    if (skeleton->find(n) < 0) return n;
  }
}

Skeleton skeleton_with_root(const Vec3& position, std::string_view name) {
  check_position(position, "new skeleton");
  return Skeleton({Joint{unique_joint_name(nullptr, name), position, -1}});
}

Skeleton add_child_joint(const Skeleton& skeleton, int parent, const Vec3& position, std::string_view name) {
  check_joint(skeleton, parent, "add joint");
  check_position(position, "add joint");
  std::vector<Joint> joints = skeleton.joints();
  joints.push_back(Joint{unique_joint_name(&skeleton, name), position, parent});
  return Skeleton(std::move(joints));
}

Skeleton subdivide_bone(const Skeleton& skeleton, int child, double t) {
  check_joint(skeleton, child, "subdivide bone");
  const Joint& c = skeleton.joint(child);
  if (c.parent < 0) throw InvalidInput("subdivide bone: '" + c.name + "' is the root; no bone ends there");
  if (!(t > 0 && t < 1)) throw InvalidInput("subdivide bone: the split point must lie strictly inside the bone");
  const Joint& p = skeleton.joint(c.parent);
  std::vector<Joint> joints = skeleton.joints();
  const auto [stem, side] = split_side(c.name);
  const int mid = skeleton.joint_count();
  joints.push_back(
      Joint{unique_joint_name(&skeleton, stem + ".mid" + side), p.position + t * (c.position - p.position), c.parent});
  joints[static_cast<size_t>(child)].parent = mid;
  return Skeleton(std::move(joints));
}

std::vector<int> remap_after_removal(int joint_count, const std::vector<int>& removed) {
  std::vector<int> map(static_cast<size_t>(std::max(joint_count, 0)), 0);
  size_t r = 0;
  int next = 0;
  for (int j = 0; j < joint_count; ++j) {
    if (r < removed.size() && removed[r] == j) {
      map[static_cast<size_t>(j)] = -1;
      ++r;
    } else {
      map[static_cast<size_t>(j)] = next++;
    }
  }
  return map;
}

namespace {
// The skeleton without `removed` (ascending); parents of survivors are re-pointed by `new_parent` first.
Skeleton without(const Skeleton& skeleton, const std::vector<int>& removed, const std::vector<int>& new_parent) {
  const std::vector<int> map = remap_after_removal(skeleton.joint_count(), removed);
  std::vector<Joint> joints;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    if (map[static_cast<size_t>(j)] < 0) continue;
    Joint x = skeleton.joint(j);
    const int p = new_parent[static_cast<size_t>(j)];
    x.parent = p < 0 ? -1 : map[static_cast<size_t>(p)];
    joints.push_back(std::move(x));
  }
  return Skeleton(std::move(joints));
}
}  // namespace

Skeleton dissolve_joint(const Skeleton& skeleton, int joint) {
  check_joint(skeleton, joint, "dissolve joint");
  const Joint& j = skeleton.joint(joint);
  if (skeleton.joint_count() == 1) throw InvalidInput("dissolve joint: '" + j.name + "' is the only joint");
  if (j.parent < 0 && skeleton.children(joint).size() != 1)
    throw InvalidInput("dissolve joint: the root '" + j.name + "' has " +
                       std::to_string(skeleton.children(joint).size()) +
                       " children; only a root with one child can be dissolved (that child becomes the root)");
  std::vector<int> parent(static_cast<size_t>(skeleton.joint_count()));
  for (int k = 0; k < skeleton.joint_count(); ++k) {
    const int p = skeleton.joint(k).parent;
    parent[static_cast<size_t>(k)] = p == joint ? j.parent : p;
  }
  return without(skeleton, {joint}, parent);
}

std::vector<int> subtree_of(const Skeleton& skeleton, int joint) {
  check_joint(skeleton, joint, "subtree");
  std::vector<int> out{joint}, stack{joint};
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    for (int c : skeleton.children(j)) {
      out.push_back(c);
      stack.push_back(c);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

Skeleton delete_subtree(const Skeleton& skeleton, int joint) {
  check_joint(skeleton, joint, "delete subtree");
  if (skeleton.joint(joint).parent < 0)
    throw InvalidInput("delete subtree: '" + skeleton.joint(joint).name + "' is the root (that is the whole skeleton)");
  std::vector<int> parent(static_cast<size_t>(skeleton.joint_count()));
  for (int k = 0; k < skeleton.joint_count(); ++k) parent[static_cast<size_t>(k)] = skeleton.joint(k).parent;
  return without(skeleton, subtree_of(skeleton, joint), parent);
}

Skeleton symmetrize(const Skeleton& skeleton, const SymmetryPlane& plane, MirrorSource source, bool centre_unsided,
                    SymmetrizeReport* report) {
  SymmetrizeReport rep;
  int left = 0, right = 0;
  for (const Joint& j : skeleton.joints()) {
    const char s = side_of(j.name);
    left += s == 'L';
    right += s == 'R';
  }
  if (left + right == 0)
    throw InvalidInput("symmetrize: no joint is named for a side (\".L\" / \".R\"); name one side first");
  const char from = source == MirrorSource::Left    ? 'L'
                    : source == MirrorSource::Right ? 'R'
                                                    : (left >= right ? 'L' : 'R');
  std::vector<Joint> joints = skeleton.joints();
  const int n = skeleton.joint_count();
  // twin[j] for every joint of the source side, created in topological order so parents come first.
  std::vector<int> twin(static_cast<size_t>(n), -1);
  for (int j : skeleton.topological_order()) {
    const Joint& src = skeleton.joint(j);
    if (side_of(src.name) != from) {
      if (centre_unsided && side_of(src.name) == 0 && std::abs(plane.signed_distance(src.position)) > 0) {
        joints[static_cast<size_t>(j)].position = src.position - plane.signed_distance(src.position) * plane.normal;
        ++rep.centred;
      }
      continue;
    }
    const Vec3 image = plane.reflect(src.position);
    const std::string name = mirror_name(src.name);
    // The twin's parent: the source parent's twin if it has one, else the source parent itself (a centre joint).
    int parent = src.parent;
    if (parent >= 0 && twin[static_cast<size_t>(parent)] >= 0) parent = twin[static_cast<size_t>(parent)];
    int k = -1;
    for (int i = 0; i < static_cast<int>(joints.size()); ++i)
      if (joints[static_cast<size_t>(i)].name == name) k = i;
    if (k >= 0) {
      joints[static_cast<size_t>(k)].position = image;
      ++rep.moved;
    } else {
      k = static_cast<int>(joints.size());
      joints.push_back(Joint{name, image, parent});
      ++rep.created;
    }
    if (j < n) twin[static_cast<size_t>(j)] = k;
  }
  Skeleton out(std::move(joints));
  rep.message = "symmetrized from the " + std::string(from == 'L' ? "left (.L)" : "right (.R)") +
                " side: " + std::to_string(rep.created) + " joints created, " + std::to_string(rep.moved) +
                " moved to the mirror image" +
                (centre_unsided ? ", " + std::to_string(rep.centred) + " centre joints put on the plane" : "");
  if (report) *report = rep;
  return out;
}

std::string side_suffix_at(const SymmetryPlane& plane, const Vec3& left, const Vec3& position, double tolerance) {
  const double d = plane.signed_distance(position);
  if (std::abs(d) <= tolerance) return {};
  const double s = left.dot(plane.normal) >= 0 ? d : -d;
  return s > 0 ? ".L" : ".R";
}

std::optional<Vec3> left_from_labels(const Skeleton& skeleton, const SymmetryPlane& plane) {
  double sum = 0;
  int pairs = 0;
  for (const Joint& j : skeleton.joints()) {
    if (side_of(j.name) != 'L') continue;
    const int k = skeleton.find(mirror_name(j.name));
    if (k < 0) continue;
    sum += plane.signed_distance(j.position) - plane.signed_distance(skeleton.joint(k).position);
    ++pairs;
  }
  if (pairs == 0 || sum == 0) return std::nullopt;
  return sum > 0 ? plane.normal : Vec3(-plane.normal);
}

}  // namespace zoo
