#pragma once
// The animation model: a clip of keyed handle targets and its evaluation at any frame.
//
// A clip has an fps and a frame range [first_frame, last_frame]. Each track belongs to one handle of the rig,
// named by joint (its centre vertex) or, for other handles, by pseudo-mesh vertex index, so a clip survives
// rig rebuilds (new weights, new δ). A track holds keys (frame -> target position) sorted by frame; the key's
// interpolation says how the value goes from that key to the next one:
//   constant  the key's value until the next key (a step at the next key)
//   linear    straight line to the next key's value
//   smooth    cubic Hermite to the next key with automatic Catmull-Rom tangents
//             m_k = (p_{k+1} - p_{k-1}) / (t_{k+1} - t_{k-1}) (per frame), and m = 0 at the first and last key
//             (clamped ends), so two adjacent smooth segments join C1.
// Before the first key a track holds the first key's value, after the last the last key's value. A handle with
// no track (or a track with no key) stays where it is: its position when baking starts (the rig's current
// handle target: the saved pose, or rest).
//
// Its JSON form is zoo/animation_json.h; posing it frame by frame is zoo/animation_bake.h.
#include <optional>
#include <string>
#include <vector>

#include "zoo/mesh.h"

namespace zoo {

enum class Interpolation { Constant, Linear, Smooth };

/// "constant" / "linear" / "smooth".
const char* interpolation_name(Interpolation i);

struct AnimationKey {
  double frame = 0;                                ///< finite
  Vec3 position = Vec3::Zero();                    ///< target of the handle at that frame (finite)
  Interpolation interpolation = Interpolation::Smooth;  ///< from this key to the next
  bool operator==(const AnimationKey&) const = default;
};

struct AnimationTrack {
  std::string joint;        ///< joint name (the joint's centre vertex is the handle); empty for a vertex handle
  int pseudo_vertex = -1;   ///< with an empty joint: the pseudo-mesh vertex that is the handle
  std::vector<AnimationKey> keys;  ///< strictly increasing frames

  /// Inserts a key, replacing one at the same frame; keeps the keys sorted. InvalidInput on non-finite data.
  void set_key(const AnimationKey& key);
  /// The track's value at a (fractional) frame, or nullopt if it has no key.
  std::optional<Vec3> evaluate(double frame) const;
  /// "joint 'foot.L'" or "pseudo vertex 812", for messages.
  std::string label() const;
  bool operator==(const AnimationTrack&) const = default;
};

struct AnimationClip {
  double fps = 24.0;   ///< > 0
  int first_frame = 0;
  int last_frame = 23;  ///< >= first_frame
  std::vector<AnimationTrack> tracks;  ///< at most one per handle

  int frame_count() const { return last_frame - first_frame + 1; }
  /// The track of a joint / pseudo vertex, or nullptr.
  const AnimationTrack* find_joint(const std::string& joint) const;
  AnimationTrack* find_joint(const std::string& joint);
  /// Throws InvalidInput naming the fault (fps, range, non-finite or unsorted keys, duplicate tracks, a track
  /// naming nothing).
  void validate() const;
  bool operator==(const AnimationClip&) const = default;
};

}  // namespace zoo
