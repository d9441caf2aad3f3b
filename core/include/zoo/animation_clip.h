#pragma once
// The animation model: a clip of keyed handle targets and its evaluation at any frame.
//
// A clip has an fps and a frame range [first_frame, last_frame]. Each track belongs to one handle of the rig,
// named by joint (its centre vertex) or, for other handles, by pseudo-mesh vertex index, so a clip survives
// rig rebuilds (new weights, new δ). A track holds keys (frame -> target position) sorted by frame; the key's
// interpolation says how the value goes from that key to the next one:
//   constant  the key's value until the next key (a step at the next key)
//   linear    straight line to the next key's value
//   smooth    per coordinate (x, y, z: the graph editor's channels) a cubic Bézier in (frame, value) from the
//             key through its right handle and the next key's left handle (BezierHandle, Blender's F-curves).
//             Handle types: auto (the default, and what every file without handles has): the Catmull-Rom slope
//             m_k = (p_{k+1} - p_{k-1}) / (t_{k+1} - t_{k-1}) (per frame), m = 0 at the first and last key
//             (clamped ends), handles a third of the way to the neighbouring keys in frames, which is exactly
//             the cubic Hermite with Catmull-Rom tangents smooth keys always had (computed as that Hermite
//             when both ends of a segment are auto), so adjacent smooth segments join C1; auto-clamped (what
//             the graph editor gives new keys, Blender's default): the same, but flat at a local extremum and
//             at most 3 × the smaller neighbouring secant, so the curve never overshoots its keys; vector (each
//             handle points a third of the way to the neighbouring key); aligned and free (handles as stored;
//             aligned ones are kept collinear by AnimationTrack::set_handle). When a segment's two handles
//             together reach further in frames than the segment is long they are scaled down, so the curve
//             stays a function of the frame.
// Extrapolation (per track, all its channels; AnimationTrack::extrapolation):
//   constant  before the first key the first key's value, after the last the last key's value (the default);
//   linear    the end segment continued at its end slope (the secant for linear and smooth ends, the handle's
//             slope for bezier, flat after a constant key); smooth and auto tangents at the ends become the end
//             secant, so the curve runs into the line C1;
//   cyclic    the keys repeat with period last − first key frame (key the first pose again at the last frame
//             for a seamless cycle); smooth, auto and vector handles at the ends see the wrapped neighbours,
//             so the loop is C1 across the seam;
//   cyclic-offset  the same, each period shifted by the last key's value − the first's (Blender's "repeat with
//             offset"): a walk with root motion keeps walking forward beyond its keys; the neighbours across the
//             seam are shifted too, so it is C1 there. Rotation keys repeat as under cyclic (no offset).
// A handle with no track (or a track with no key) stays where it is: its position when baking starts (the
// rig's current handle target: the saved pose, or rest).
//
// Rotation channel (joint tracks only; RotationKey, AnimationTrack::rotation_keys, evaluate_rotation): absolute
// rotations (rest → posed, mesh coordinates) of the bones starting at the track's joint, about the joint (the
// rig's rotation handle, zoo/rig.h); keys independent of the position keys' frames. constant: a step; linear:
// slerp; smooth: squad (Shoemake) with the inner quadrangle points from the neighbouring keys (the end keys
// are their own: no neighbour), so adjacent smooth segments have continuous angular direction (rotation keys
// have no Bézier handles). The track's extrapolation applies (linear: continues at the end segment's angular
// speed). A track with rotation keys and no position keys rotates its joint without pinning its position.
//
// Bone channels (joint tracks only; AnimationTrack::bone_rotation_keys, bone_head_keys): the rigid motion of the
// one bone ending at the track's joint (the bone exporters name after the joint): its absolute rotation (rest →
// posed, about its head), interpolated like the rotation channel, and its head's position, interpolated like
// the position keys. Imports of files animated per bone key them (zoo/rig_import.h). ARAP posing ignores them;
// a clip whose tracks key every bone's motion through them, consistently with its position and rotation keys,
// is played exactly as keyed, without the ARAP solve (animation_bake.h, "Rigid bone motion").
//
// The clip is a field of zoo::Project (Project::animation), read and written with the project file; its JSON
// form is zoo/animation_json.h; posing it frame by frame is zoo/animation_bake.h. AnimationTrack::evaluate is
// the one place a value between keys is computed (the editor, bake() and so every exporter call it).
//
// Extending the model (new data must round-trip and be validated in one place each):
//   a per-key field (e.g. Bézier handles, a rotation value)  AnimationKey, its JSON in animation_json.cpp
//                                                             (reader and writer), its checks in clip_fault
//   a per-track setting (e.g. extrapolation), a channel      AnimationTrack, the same three places, and
//     (e.g. rotation keys beside position keys)              evaluate() (or a sibling for the new channel)
//   a new interpolation                                      Interpolation, interpolation_name, the JSON
//                                                             names, and evaluate()'s switch
// Generated keys (a gait, an import) are ordinary keys written with AnimationTrack::set_key.
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "zoo/mesh.h"

namespace zoo {

enum class Interpolation { Constant, Linear, Smooth };
/// Bézier handle types (Blender's): see the top of this file.
enum class HandleType { Auto, AutoClamped, Vector, Aligned, Free };
enum class Extrapolation { Constant, Linear, Cyclic, CyclicOffset };
/// The graph editor's channels of a track: the position's coordinates and the rotation (drawn as its angle).
enum class AnimationChannel { X, Y, Z, Rotation };

/// "constant" / "linear" / "smooth".
const char* interpolation_name(Interpolation i);
/// "auto" / "auto-clamped" / "vector" / "aligned" / "free".
const char* handle_type_name(HandleType t);
/// "constant" / "linear" / "cyclic" / "cyclic-offset".
const char* extrapolation_name(Extrapolation e);

/// One coordinate's Bézier handles at a key: offsets (frames, value) from the key. left.x() <= 0 <= right.x().
/// Stored offsets are what aligned and free handles use; auto-clamped, auto and vector handles are computed from
/// the neighbouring keys when evaluated (AnimationTrack::effective_handle), whatever is stored.
struct BezierHandle {
  HandleType type = HandleType::Auto;
  Eigen::Vector2d left = Eigen::Vector2d::Zero();
  Eigen::Vector2d right = Eigen::Vector2d::Zero();
  bool operator==(const BezierHandle&) const = default;
};

struct AnimationKey {
  double frame = 0;                                     ///< finite
  Vec3 position = Vec3::Zero();                         ///< target of the handle at that frame (finite)
  Interpolation interpolation = Interpolation::Smooth;  ///< from this key to the next
  std::array<BezierHandle, 3> handles{};                ///< x, y, z (used by smooth segments)
  bool operator==(const AnimationKey&) const = default;
};

struct RotationKey {
  double frame = 0;                                              ///< finite
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  ///< unit (set_rotation_key normalises)
  Interpolation interpolation = Interpolation::Smooth;           ///< constant, linear (slerp) or smooth (squad)
  bool operator==(const RotationKey& o) const {
    return frame == o.frame && rotation.coeffs() == o.rotation.coeffs() && interpolation == o.interpolation;
  }
};

struct AnimationTrack {
  std::string joint;               ///< joint name (the joint's centre vertex is the handle); empty for a vertex handle
  int pseudo_vertex = -1;          ///< with an empty joint: the pseudo-mesh vertex that is the handle
  std::vector<AnimationKey> keys;  ///< strictly increasing frames
  std::vector<RotationKey> rotation_keys{};  ///< strictly increasing frames; joint tracks only
  /// The bone ending at the joint (above): its rotation and its head's position; strictly increasing frames;
  /// joint tracks only.
  std::vector<RotationKey> bone_rotation_keys{};
  std::vector<AnimationKey> bone_head_keys{};
  Extrapolation extrapolation = Extrapolation::Constant;

  /// Inserts a key, replacing one at the same frame; keeps the keys sorted. InvalidInput on non-finite data.
  void set_key(const AnimationKey& key);
  /// Inserts a rotation key (normalised), replacing one at the same frame. InvalidInput on non-finite data or a
  /// zero quaternion.
  void set_rotation_key(const RotationKey& key);
  /// The track's value at a (fractional) frame, or nullopt if it has no key.
  std::optional<Vec3> evaluate(double frame) const;
  /// The rotation at a (fractional) frame (unit), or nullopt if the track has no rotation key.
  std::optional<Eigen::Quaterniond> evaluate_rotation(double frame) const;
  /// One channel's value (a coordinate; the rotation's angle in degrees, 0..180), or nullopt without keys.
  std::optional<double> evaluate_channel(AnimationChannel channel, double frame) const;
  /// The handles a smooth segment uses at key `key`, coordinate `coord` (0..2): auto and vector ones computed.
  BezierHandle effective_handle(size_t key, int coord) const;
  /// Graph-editor edit: moves one handle of key `key`, coordinate `coord` to `offset` (frames clamped to the
  /// handle's side). An auto or auto-clamped handle becomes aligned, a vector one free (as in Blender); an
  /// aligned handle turns its other side to stay collinear (its length kept). InvalidInput on a bad index or
  /// a non-finite offset.
  void set_handle(size_t key, int coord, bool right_side, const Eigen::Vector2d& offset);
  /// Sets a handle type; switching to aligned or free keeps the handles where they are now.
  void set_handle_type(size_t key, int coord, HandleType type);
  /// "joint 'foot.L'" or "pseudo vertex 812", for messages.
  std::string label() const;
  bool operator==(const AnimationTrack&) const = default;
};

struct AnimationClip {
  double fps = 24.0;  ///< > 0
  int first_frame = 0;
  int last_frame = 23;                 ///< >= first_frame
  std::vector<AnimationTrack> tracks;  ///< at most one per handle
  /// A cycle: frame last_frame + 1 continues into first_frame (baked in its periodic steady state, see
  /// animation_bake.h; JSON "loop": true, written only when set).
  bool loop = false;

  int frame_count() const { return last_frame - first_frame + 1; }
  /// The track of a joint / pseudo vertex, or nullptr.
  const AnimationTrack* find_joint(const std::string& joint) const;
  AnimationTrack* find_joint(const std::string& joint);
  /// Throws InvalidInput naming the fault (fps, range, non-finite or unsorted keys, duplicate tracks, a track
  /// naming nothing, bad handles, a non-unit rotation, rotation keys on a vertex track).
  void validate() const;
  bool operator==(const AnimationClip&) const = default;
};

}  // namespace zoo
