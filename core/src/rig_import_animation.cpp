// The animation of a rigged asset as joint keys (zoo/rig_import.h, docs/import.md): the file's first animation
// sampled at its frame rate; the node transforms composed down the tree; per frame every bone's rigid motion,
// every joint's position and, for joints with child bones, the mean rotation of those bones.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "rig_import_detail.h"
#include "text_file_util.h"
#include "zoo/error.h"
#include "zoo/frame_limits.h"

namespace zoo::detail {

namespace {

/// Samples per file (frames × nodes composed) before an import is refused: bounded work on hostile files.
constexpr double kMaxSamples = 5e7;
/// Keys per file (frames × joints) before an import is refused: each joint-frame holds a position key, rotation
/// keys and the bone channels (about 0.5 kB with the sampled bone transform), so at most about 1 GB.
constexpr double kMaxJointFrames = 2e6;

/// FBX time modes (FBX SDK's FbxTime::EMode) -> frames per second; 0 for the default / custom ones.
double fbx_time_mode_fps(int mode) {
  static const double fps[] = {0, 120, 100, 60, 50, 48, 30, 30, 29.97, 29.97, 25, 24, 1000, 23.976, 0, 96, 72, 59.94};
  return mode >= 0 && mode < static_cast<int>(std::size(fps)) ? fps[mode] : 0.0;
}

std::optional<double> meta_number(const aiMetadata* meta, const char* key) {
  if (!meta) return std::nullopt;
  for (unsigned i = 0; i < meta->mNumProperties; ++i) {
    if (std::string_view(meta->mKeys[i].C_Str()) != key || !meta->mValues[i].mData) continue;
    const void* d = meta->mValues[i].mData;
    switch (meta->mValues[i].mType) {
      case AI_INT32: return *static_cast<const int32_t*>(d);
      case AI_FLOAT: return *static_cast<const float*>(d);
      case AI_DOUBLE: return *static_cast<const double*>(d);
      default: return std::nullopt;
    }
  }
  return std::nullopt;
}

/// Index of the last key at or before t (0 before the first): keys are checked to be in time order.
template <class Key>
size_t key_before(const Key* keys, unsigned n, double t) {
  size_t lo = 0, hi = n;  // first key after t
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (keys[mid].mTime <= t)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo == 0 ? 0 : lo - 1;
}

template <class Key>
double blend(const Key* keys, unsigned n, double t, size_t& i) {
  i = key_before(keys, n, t);
  if (i + 1 >= n || keys[i + 1].mTime <= keys[i].mTime || t <= keys[i].mTime) return 0.0;
  return std::min(1.0, (t - keys[i].mTime) / (keys[i + 1].mTime - keys[i].mTime));
}

Eigen::Vector3d vec(const aiVector3D& v) { return {v.x, v.y, v.z}; }
Eigen::Quaterniond quat(const aiQuaternion& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized(); }

Eigen::Vector3d sample_vec(const aiVectorKey* keys, unsigned n, double t) {
  size_t i = 0;
  const double a = blend(keys, n, t, i);
  const Eigen::Vector3d p = vec(keys[i].mValue);
  return a > 0 ? Eigen::Vector3d((1 - a) * p + a * vec(keys[i + 1].mValue)) : p;
}

Eigen::Quaterniond sample_quat(const aiQuatKey* keys, unsigned n, double t) {
  size_t i = 0;
  const double a = blend(keys, n, t, i);
  const Eigen::Quaterniond q = quat(keys[i].mValue);
  return a > 0 ? q.slerp(a, quat(keys[i + 1].mValue)) : q;
}

template <class Key>
void check_keys(const std::string& path, const std::string& node, const Key* keys, unsigned n, const char* what) {
  for (unsigned k = 0; k < n; ++k) {
    if (!std::isfinite(keys[k].mTime))
      throw ParseError(path, 0, "animation of '" + shown(node) + "': a " + what + " key has a non-finite time");
    if (k > 0 && keys[k].mTime < keys[k - 1].mTime)
      throw ParseError(path, 0, "animation of '" + shown(node) + "': its " + what + " keys are not in time order");
  }
}

/// A linear rotation key at `frame` of the rotation `r`, on the hemisphere of `previous` (so that slerp takes
/// the short way from the key before); `previous` becomes it.
RotationKey linear_rotation_key(double frame, const Eigen::Matrix3d& r, Eigen::Quaterniond& previous) {
  Eigen::Quaterniond q(r);
  q.normalize();
  if (q.dot(previous) < 0) q.coeffs() = -q.coeffs();
  previous = q;
  RotationKey rk;
  rk.frame = frame;
  rk.rotation = q;
  rk.interpolation = Interpolation::Linear;
  return rk;
}

}  // namespace

void sample_animation(const std::string& path, const aiScene& scene, const NodeTable& nodes, const RigMapping& map,
                      const RigImportOptions& options, RigImport& out) {
  RigImportReport& rep = out.report;
  rep.animations = static_cast<int>(scene.mNumAnimations);
  const aiAnimation* anim = nullptr;
  for (unsigned a = 0; a < scene.mNumAnimations && !anim; ++a)
    if (scene.mAnimations[a] && scene.mAnimations[a]->mNumChannels > 0) anim = scene.mAnimations[a];
  if (!anim) return;
  if (rep.animations > 1)
    rep.warnings.push_back("the file holds " + std::to_string(rep.animations) + " animations; the first ('" +
                           shown(anim->mName.C_Str()) + "') was imported");
  const double tps = anim->mTicksPerSecond > 0 && std::isfinite(anim->mTicksPerSecond) ? anim->mTicksPerSecond : 25.0;

  // Channels by node; the key range.
  const size_t nn = nodes.node.size();
  std::map<std::string, std::vector<int>> by_name;
  for (size_t i = 0; i < nn; ++i) by_name[nodes.node[i]->mName.C_Str()].push_back(static_cast<int>(i));
  std::vector<const aiNodeAnim*> channel(nn, nullptr);
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min, dt = t_min;
  for (unsigned c = 0; c < anim->mNumChannels; ++c) {
    const aiNodeAnim* ch = anim->mChannels[c];
    if (!ch) continue;
    const std::string name = ch->mNodeName.C_Str();
    check_keys(path, name, ch->mPositionKeys, ch->mNumPositionKeys, "position");
    check_keys(path, name, ch->mRotationKeys, ch->mNumRotationKeys, "rotation");
    check_keys(path, name, ch->mScalingKeys, ch->mNumScalingKeys, "scaling");
    for (unsigned k = 0; k < ch->mNumPositionKeys; ++k)
      if (!vec(ch->mPositionKeys[k].mValue).allFinite())
        throw ParseError(path, 0,
                         "animation of '" + shown(name) + "': position key " + std::to_string(k) + " is not finite");
    for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) {
      const aiQuaternion& q = ch->mRotationKeys[k].mValue;
      const double norm = std::sqrt(double(q.w) * q.w + double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z);
      if (!std::isfinite(norm) || norm < 1e-12)
        throw ParseError(
            path, 0,
            "animation of '" + shown(name) + "': rotation key " + std::to_string(k) + " is not a finite rotation");
    }
    for (unsigned k = 0; k < ch->mNumScalingKeys; ++k)
      if (!vec(ch->mScalingKeys[k].mValue).allFinite())
        throw ParseError(path, 0,
                         "animation of '" + shown(name) + "': scaling key " + std::to_string(k) + " is not finite");
    const auto it = by_name.find(name);
    if (it == by_name.end()) continue;  // animates nothing of the scene
    for (int n : it->second) channel[static_cast<size_t>(n)] = ch;
    auto range = [&](const auto* keys, unsigned n) {
      for (unsigned k = 0; k < n; ++k) {
        t_min = std::min(t_min, keys[k].mTime), t_max = std::max(t_max, keys[k].mTime);
        if (k > 0 && keys[k].mTime > keys[k - 1].mTime) dt = std::min(dt, keys[k].mTime - keys[k - 1].mTime);
      }
    };
    range(ch->mPositionKeys, ch->mNumPositionKeys);
    range(ch->mRotationKeys, ch->mNumRotationKeys);
    range(ch->mScalingKeys, ch->mNumScalingKeys);
  }
  if (!std::isfinite(t_min)) return;  // no key on any node of the scene

  // Frame rate: the file's (FBX), else the keys' spacing, else the default.
  double fps = 0;
  if (const auto mode = meta_number(scene.mMetaData, "FrameRate")) {
    fps = fbx_time_mode_fps(static_cast<int>(*mode));
    if (fps == 0) fps = meta_number(scene.mMetaData, "CustomFrameRate").value_or(0.0);
  }
  if (!(fps > 0) && std::isfinite(dt)) {
    fps = tps / dt;
    if (std::abs(fps - std::round(fps)) < 1e-3 * fps) fps = std::round(fps);
  }
  if (!(fps > 0) || !std::isfinite(fps)) fps = options.default_fps;
  if (fps > 1000) throw ParseError(path, 0, "its animation's keys are closer than a thousandth of a second");
  const double f_first = std::round(t_min / tps * fps), f_last = std::round(t_max / tps * fps);
  check_frame_number(static_cast<long long>(std::clamp(f_first, -1e12, 1e12)), path + ": animation start");
  check_frame_number(static_cast<long long>(std::clamp(f_last, -1e12, 1e12)), path + ": animation end");
  const int first = static_cast<int>(f_first), last = static_cast<int>(f_last);
  check_frame_range(first, last, path + ": animation");
  const int nf = last - first + 1;

  // Nodes whose world transform is needed: the bones' nodes and their ancestors.
  std::vector<char> needed(nn, 0);
  for (int n : map.bone_node)
    for (int p = n; p >= 0 && !needed[static_cast<size_t>(p)]; p = nodes.parent[static_cast<size_t>(p)])
      needed[static_cast<size_t>(p)] = 1;
  const double work = static_cast<double>(nf) * static_cast<double>(std::count(needed.begin(), needed.end(), 1));
  const double keyed = static_cast<double>(nf) * static_cast<double>(out.skeleton.joint_count());
  if (keyed > kMaxJointFrames)
    throw ParseError(path, 0,
                     "its animation (" + std::to_string(nf) + " frames) is too long to import as keys of its " +
                         std::to_string(out.skeleton.joint_count()) + " joints (frames × joints beyond 2·10⁶)");
  if (work > kMaxSamples)
    throw ParseError(path, 0,
                     "its animation (" + std::to_string(nf) + " frames) is too long to sample for its " +
                         std::to_string(map.bone_node.size()) + " bones");
  // Rest locals decomposed (channels replace their parts).
  std::vector<Eigen::Vector3d> rest_t(nn), rest_s(nn);
  std::vector<Eigen::Quaterniond> rest_r(nn);
  for (size_t i = 0; i < nn; ++i) {
    if (!needed[i] || !channel[i]) continue;
    const Eigen::Matrix4d L = to_eigen(nodes.node[i]->mTransformation);
    const Eigen::Isometry3d R = rigid_part(L);
    rest_t[i] = L.topRightCorner<3, 1>();
    rest_r[i] = Eigen::Quaterniond(R.linear());
    rest_s[i] = (R.linear().transpose() * L.topLeftCorner<3, 3>()).diagonal();
  }

  const Skeleton& sk = out.skeleton;
  const int nb = sk.bone_count(), nj = sk.joint_count();
  std::vector<Eigen::Matrix4d> bind_inv(static_cast<size_t>(nb));
  for (int b = 0; b < nb; ++b) bind_inv[static_cast<size_t>(b)] = map.bone_bind[static_cast<size_t>(b)].inverse();
  AnimationClip clip;
  clip.fps = fps;
  clip.first_frame = first;
  clip.last_frame = last;
  clip.tracks.resize(static_cast<size_t>(nj));
  for (int j = 0; j < nj; ++j) {
    clip.tracks[static_cast<size_t>(j)].joint = sk.joint(j).name;
    clip.tracks[static_cast<size_t>(j)].keys.reserve(static_cast<size_t>(nf));
    if (!sk.children(j).empty()) clip.tracks[static_cast<size_t>(j)].rotation_keys.reserve(static_cast<size_t>(nf));
    if (sk.bone_of_joint(j) >= 0) {
      clip.tracks[static_cast<size_t>(j)].bone_rotation_keys.reserve(static_cast<size_t>(nf));
      clip.tracks[static_cast<size_t>(j)].bone_head_keys.reserve(static_cast<size_t>(nf));
    }
  }
  std::vector<Eigen::Quaterniond> previous_bone(static_cast<size_t>(nb), Eigen::Quaterniond::Identity());
  // A rotation handle turns all the bones starting at its joint alike (rig.h): joints whose bones turn alike in
  // every frame (chains; forks of rigidly joined bones) get rotation keys; at other forks the ARAP finds the
  // bones' turns from the positions of their joints.
  std::vector<char> rotating(static_cast<size_t>(nj), 0);
  for (int j = 0; j < nj; ++j) rotating[static_cast<size_t>(j)] = sk.children(j).empty() ? 0 : 1;
  out.frames.assign(static_cast<size_t>(nf), std::vector<Eigen::Isometry3d>(static_cast<size_t>(nb)));
  std::vector<Eigen::Matrix4d> G(nn, Eigen::Matrix4d::Identity());
  std::vector<Eigen::Quaterniond> previous(static_cast<size_t>(nj), Eigen::Quaterniond::Identity());
  for (int k = 0; k < nf; ++k) {
    const double t = static_cast<double>(first + k) / fps * tps;
    for (size_t i = 0; i < nn; ++i) {
      if (!needed[i]) continue;
      Eigen::Matrix4d L;
      if (const aiNodeAnim* ch = channel[i]) {
        const Eigen::Vector3d tr =
            ch->mNumPositionKeys ? sample_vec(ch->mPositionKeys, ch->mNumPositionKeys, t) : rest_t[i];
        const Eigen::Quaterniond r =
            ch->mNumRotationKeys ? sample_quat(ch->mRotationKeys, ch->mNumRotationKeys, t) : rest_r[i];
        const Eigen::Vector3d sc =
            ch->mNumScalingKeys ? sample_vec(ch->mScalingKeys, ch->mNumScalingKeys, t) : rest_s[i];
        L.setIdentity();
        L.topLeftCorner<3, 3>() = r.toRotationMatrix() * sc.asDiagonal();
        L.topRightCorner<3, 1>() = tr;
      } else {
        L = to_eigen(nodes.node[i]->mTransformation);
      }
      const int p = nodes.parent[i];
      G[i] = p < 0 ? L : Eigen::Matrix4d(G[static_cast<size_t>(p)] * L);
    }
    std::vector<Eigen::Isometry3d>& T = out.frames[static_cast<size_t>(k)];
    for (int b = 0; b < nb; ++b) {
      T[static_cast<size_t>(b)] =
          rigid_part(G[static_cast<size_t>(map.bone_node[static_cast<size_t>(b)])] * bind_inv[static_cast<size_t>(b)]);
      if (!T[static_cast<size_t>(b)].matrix().allFinite())
        throw ParseError(path, 0,
                         "its animation moves joint '" + shown(sk.joint(sk.bone(b).child_joint).name) +
                             "' to a non-finite place at frame " + std::to_string(first + k));
    }
    // Every bone's own motion (the bone channels: its rotation and its head): the file's motion exactly.
    for (int b = 0; b < nb; ++b) {
      AnimationTrack& track = clip.tracks[static_cast<size_t>(sk.bone(b).child_joint)];
      AnimationKey head;
      head.frame = first + k;
      head.position = T[static_cast<size_t>(b)] * sk.joint(sk.bone(b).parent_joint).position;
      head.interpolation = Interpolation::Linear;
      track.bone_head_keys.push_back(head);
      track.bone_rotation_keys.push_back(
          linear_rotation_key(first + k, T[static_cast<size_t>(b)].linear(), previous_bone[static_cast<size_t>(b)]));
    }
    for (int j = 0; j < nj; ++j) {
      const auto& kids = sk.children(j);
      for (size_t c = 1; c < kids.size() && rotating[static_cast<size_t>(j)]; ++c) {
        const Eigen::Quaterniond a(T[static_cast<size_t>(sk.bone_of_joint(kids[0]))].linear());
        const Eigen::Quaterniond b(T[static_cast<size_t>(sk.bone_of_joint(kids[c]))].linear());
        if (a.angularDistance(b) > 1e-6) rotating[static_cast<size_t>(j)] = 0;
      }
    }
    for (int j = 0; j < nj; ++j) {
      AnimationTrack& track = clip.tracks[static_cast<size_t>(j)];
      const Vec3 rest = sk.joint(j).position;
      Vec3 pos = Vec3::Zero();
      if (sk.bone_of_joint(j) >= 0) {
        pos = T[static_cast<size_t>(sk.bone_of_joint(j))] * rest;
      } else {  // the root: where its bones put it
        for (int c : sk.children(j)) pos += T[static_cast<size_t>(sk.bone_of_joint(c))] * rest;
        pos /= static_cast<double>(sk.children(j).size());
      }
      AnimationKey key;
      key.frame = first + k;
      key.position = pos;
      key.interpolation = Interpolation::Linear;
      track.keys.push_back(key);
      if (rotating[static_cast<size_t>(j)] == 0) continue;
      track.rotation_keys.push_back(
          linear_rotation_key(first + k, T[static_cast<size_t>(sk.bone_of_joint(sk.children(j)[0]))].linear(),
                              previous[static_cast<size_t>(j)]));
    }
  }
  for (int j = 0; j < nj; ++j)
    if (!rotating[static_cast<size_t>(j)]) clip.tracks[static_cast<size_t>(j)].rotation_keys.clear();
  rep.fps = fps;
  try {
    clip.validate();
  } catch (const InvalidInput& e) {
    throw ParseError(path, 0, std::string("its animation does not give a valid clip: ") + e.what());
  }
  out.clip = std::move(clip);
}

}  // namespace zoo::detail
