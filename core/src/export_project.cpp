#include "zoo/export_project.h"

#include <chrono>
#include <optional>
#include <cmath>
#include <filesystem>

#include "zoo/error.h"
#include "zoo/export_scene.h"
#include "zoo/fbx_export.h"
#include "zoo/gltf_export.h"
#include "zoo/mesh_io.h"
#include "zoo/mesh_sequence_export.h"
#include "zoo/point_cache_export.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/util.h"

namespace zoo {

namespace {

/// Progress of a stage mapped into [lo, hi] of the whole (empty stays empty, so no work is done for it).
ProgressCallback sub_progress(const ProgressCallback& cb, double lo, double hi) {
  if (!cb) return {};
  return [cb, lo, hi](double f, std::string_view stage) { return cb(lo + (hi - lo) * f, stage); };
}

}  // namespace

const char* export_format_extension(ExportFormat format) {
  switch (format) {
    case ExportFormat::Glb: return "glb";
    case ExportFormat::Gltf: return "gltf";
    case ExportFormat::Fbx: return "fbx";
    case ExportFormat::ObjSequence: return "obj";
    case ExportFormat::PlySequence: return "ply";
    case ExportFormat::PointCache: return "pc2";
  }
  return "glb";
}

const char* export_format_label(ExportFormat format) {
  switch (format) {
    case ExportFormat::Glb: return "glTF binary (.glb)";
    case ExportFormat::Gltf: return "glTF (.gltf + .bin)";
    case ExportFormat::Fbx: return "FBX (.fbx)";
    case ExportFormat::ObjSequence: return "OBJ sequence (.obj per frame)";
    case ExportFormat::PlySequence: return "PLY sequence (.ply per frame)";
    case ExportFormat::PointCache: return "Point cache (.pc2 + rest .obj)";
  }
  return "glTF binary (.glb)";
}

std::optional<ExportFormat> export_format_from_path(const std::string& path) {
  const std::string ext = mesh_file_extension(path);  // lower case, no dot
  for (ExportFormat f : kExportFormats)
    if (ext == export_format_extension(f)) return f;
  return std::nullopt;
}

void check_export_options(const ExportOptions& o, const AnimationClip& clip) {
  if (o.path.empty()) throw InvalidInput("export: no output file given");
  const auto by_ext = export_format_from_path(o.path);
  if (!by_ext || *by_ext != o.format)
    throw InvalidInput("export: " + o.path + ": a " + export_format_label(o.format) + " export needs a ." +
                       export_format_extension(o.format) + " file name");
  if (o.fps && !(std::isfinite(*o.fps) && *o.fps > 0))
    throw InvalidInput("export: the frame rate must be a positive number (got " + std::to_string(*o.fps) + ")");
  const int first = o.first_frame.value_or(clip.first_frame), last = o.last_frame.value_or(clip.last_frame);
  if (first > last)
    throw InvalidInput("export: first frame " + std::to_string(first) + " is after the last frame " +
                       std::to_string(last));
  if (o.refine_iterations < 0) throw InvalidInput("export: the refinement iteration count must be >= 0");
}

ExportReport export_animation(Rig& rig, const AnimationClip& clip_in, UpAxis up, double metres_per_unit,
                              const ExportOptions& o, const ProgressCallback& progress) {
  clip_in.validate();
  check_export_options(o, clip_in);
  AnimationClip clip = clip_in;
  if (o.fps) clip.fps = *o.fps;
  const int first = o.first_frame.value_or(clip.first_frame), last = o.last_frame.value_or(clip.last_frame);

  ExportReport rep;
  auto t = std::chrono::steady_clock::now();
  // A mesh sequence wants the project's own skinned surface of every frame (DQS included); glTF / FBX only the
  // bone transforms (their clients skin).
  const bool sequence = stores_surfaces(o.format);
  const BakedClip baked = bake(rig, clip, first, last, {}, sub_progress(progress, 0.0, 0.8));
  rep.bake_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  report_progress(progress, 0.8, "building the scene");
  const ExportScene scene =
      make_export_scene(rig, baked.frames, clip.fps, baked.first_frame, up, metres_per_unit,
                        o.name.empty() ? std::string("animal") : o.name, sequence, sequence ? o.refine_iterations : 0);
  rep.scene_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  const ProgressCallback wp = sub_progress(progress, 0.85, 1.0);
  switch (o.format) {
    case ExportFormat::Glb:
    case ExportFormat::Gltf: {
      GltfOptions go;
      go.times_from_zero = first < 0;  // glTF has no negative key times
      rep.files = write_gltf(o.path, scene, go, wp);
      break;
    }
    case ExportFormat::Fbx:
      write_fbx(o.path, scene, wp);
      rep.files.push_back(o.path);
      break;
    case ExportFormat::ObjSequence:
    case ExportFormat::PlySequence: rep.files = write_mesh_sequence(o.path, scene, {}, wp); break;
    case ExportFormat::PointCache: rep.files = write_point_cache(o.path, scene, wp); break;
  }
  rep.write_ms = ms_since(t);
  rep.first_frame = first;
  rep.last_frame = last;
  rep.frame_count = scene.frame_count();
  rep.fps = clip.fps;
  rep.bone_count = scene.bone_count();
  rep.vertex_count = static_cast<int>(scene.V.rows());
  return rep;
}

ExportReport export_project_animation(const Project& project, const std::string& project_path,
                                      const ExportOptions& options, const ProgressCallback& progress) {
  const std::string where = project_path.empty() ? std::string("the project") : project_path;
  const std::optional<AnimationClip>& clip = project.animation;
  if (!clip) throw InvalidInput(where + ": the project has no animation to export");
  check_export_options(options, *clip);  // before the rig: a wrong file name fails at once

  // What the rig, the bake and the exporter refuse about this project's data (a zero-length bone, a track of
  // an unknown joint, a frame whose pose is beyond float32) names the project.
  auto named = [&](const InvalidInput& e) {
    const std::string m = e.what();
    return m.rfind(where, 0) == 0 ? InvalidInput(m) : InvalidInput(where + ": " + m);
  };
  auto t = std::chrono::steady_clock::now();
  RigFromProjectReport rr;
  std::optional<Rig> rig;
  try {
    rig.emplace(rig_from_project(project, sub_progress(progress, 0.0, 0.1), {}, &rr));
  } catch (const InvalidInput& e) {
    throw named(e);
  }
  const double rig_ms = ms_since(t);

  ExportOptions o = options;
  if (o.name.empty() && !project_path.empty()) o.name = std::filesystem::path(project_path).stem().string();
  ExportReport rep;
  try {
    rep = export_animation(*rig, *clip, project.up, project.metres_per_unit, o, sub_progress(progress, 0.1, 1.0));
  } catch (const InvalidInput& e) {
    throw named(e);
  }
  rep.rig_ms = rig_ms;
  rep.weights_recomputed = rr.weights_recomputed;
  rep.stale_reason = rr.stale_reason;
  return rep;
}

}  // namespace zoo
