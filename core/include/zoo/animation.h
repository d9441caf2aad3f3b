#pragma once
// The animation model: a clip of keyed handle targets, its evaluation at any frame, its JSON form (the `.zoo`
// project's "animation" object) and baking (posing frame after frame into per-frame bone transforms).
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
// JSON (what the project's "animation" object holds):
//   { "fps": 24, "first_frame": 0, "last_frame": 23,
//     "tracks": [ { "joint": "foot.L",            "keys": [ { "frame": 0, "position": [x, y, z],
//                                                              "interpolation": "smooth" }, ... ] },
//                 { "pseudo_vertex": 812,        "keys": [ ... ] } ] }
// "interpolation" is "constant" | "linear" | "smooth" (default "smooth"); frames are numbers (fractional allowed).
//
// Baking (bake()): the rig's handle set becomes its own handles plus every tracked handle, the pose is reset
// to rest (the warm start forgotten) and the frames are posed one after the other from the clip's first frame
// (or `first` if earlier): the first posed frame with BakeOptions::first_iterations ARAP iterations (from rest),
// every later one with BakeOptions::iterations (20), warm-started from the previous frame. Frames before
// `first` are posed but not returned, so frame N has the same pose whatever range is exported, and the same
// inputs give the same bits (the editor, `zooworld-cli pose --frame N` and every exporter bake this way).
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "zoo/mesh.h"
#include "zoo/progress.h"
#include "zoo/rig.h"

namespace zoo {

struct Project;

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
  /// A cycle: frame last_frame + 1 continues into first_frame (baked in its periodic steady state; JSON
  /// "loop": true, written only when set).
  bool loop = false;

  int frame_count() const { return last_frame - first_frame + 1; }
  /// The track of a joint / pseudo vertex, or nullptr.
  const AnimationTrack* find_joint(const std::string& joint) const;
  AnimationTrack* find_joint(const std::string& joint);
  /// Throws InvalidInput naming the fault (fps, range, non-finite or unsorted keys, duplicate tracks, a track
  /// naming nothing).
  void validate() const;
  bool operator==(const AnimationClip&) const = default;
};

/// The clip as the project's "animation" JSON object (fixed key order).
nlohmann::ordered_json animation_to_json(const AnimationClip& clip);
/// Reads a clip; ParseError "SOURCE: /animation/tracks/2/keys/0/frame: expected a number, found \"x\"" naming the
/// JSON pointer (rooted at `pointer`), also for the faults validate() finds.
/// @param[in] j        the "animation" object
/// @param[in] source   file name for messages (e.g. the project path)
/// @param[in] pointer  JSON pointer of `j` in its file ("/animation")
AnimationClip animation_from_json(const nlohmann::json& j, const std::string& source = "animation",
                                  const std::string& pointer = "/animation");

/// The project's clip, or nullopt when it has none (animation null). ParseError as animation_from_json.
std::optional<AnimationClip> project_animation(const Project& project, const std::string& project_path = "project");
/// Stores the clip in project.animation (validated first).
void set_project_animation(Project& project, const AnimationClip& clip);

/// The rig handle (pseudo-mesh vertex) of each track, in track order. InvalidInput naming the track when its
/// joint is not in the rig's skeleton or its vertex is not in the pseudo mesh.
std::vector<int> track_handle_vertices(const Rig& rig, const AnimationClip& clip);

struct BakeOptions {
  int iterations = 20;         ///< ARAP iterations per frame after the first (warm-started)
  int first_iterations = 100;  ///< ARAP iterations of the first posed frame (from rest)
  bool keep_surfaces = false;  ///< also return the skinned surface of every frame
  /// Looping clips: settle passes over the loop until the pose after the last frame moves less than
  /// loop_tolerance × the pseudo mesh's bounding-box diagonal between passes (at most loop_passes passes).
  int loop_passes = 100;
  double loop_tolerance = 1e-8;
};

struct BakedClip {
  int first_frame = 0;  ///< frame number of frames[0]
  double fps = 24.0;
  /// frames[k][b]: bone b's rigid transform rest -> posed at frame first_frame + k (Rig::bone_transforms()).
  std::vector<std::vector<Eigen::Isometry3d>> frames;
  /// With keep_surfaces: #V by 3 skinned surface per frame (Rig::posed_surface()).
  std::vector<Points> surfaces;
  int frame_count() const { return static_cast<int>(frames.size()); }
};

/// Poses frames `first`..`last` of the clip (see the header comment). The rig is left at frame `last`, with
/// the union handle set.
/// @param[in,out] rig       posed; handles extended by the tracked ones
/// @param[in]     clip      validated
/// @param[in]     first     first frame returned (first <= last)
/// @param[in]     last      last frame returned
/// @param[in]     progress  once per posed frame; false cancels (Cancelled)
/// Throws InvalidInput (invalid clip, unknown handle, first > last), Cancelled.
BakedClip bake(Rig& rig, const AnimationClip& clip, int first, int last, const BakeOptions& options = {},
               const ProgressCallback& progress = {});
inline BakedClip bake(Rig& rig, const AnimationClip& clip, const BakeOptions& options = {},
                      const ProgressCallback& progress = {}) {
  return bake(rig, clip, clip.first_frame, clip.last_frame, options, progress);
}

}  // namespace zoo
