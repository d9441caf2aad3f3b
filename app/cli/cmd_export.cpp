// zooworld-cli export PROJECT -o OUT.(glb|gltf|fbx|obj|ply) [--fps F] [--frames A:B] [--progress]: bakes the
// project's animation (zoo/animation.h) and writes it as glTF 2.0, FBX or a baked mesh sequence.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <tuple>

#include "command.h"
#include "zoo/animation.h"
#include "zoo/error.h"
#include "zoo/fbx_export.h"
#include "zoo/gltf_export.h"
#include "zoo/mesh_io.h"
#include "zoo/mesh_sequence_export.h"
#include "zoo/project.h"
#include "zoo/rig.h"

namespace zoo::cli {
namespace {

const char* kUsage =
    "zooworld-cli export PROJECT -o OUT.(glb|gltf|fbx|obj|ply) [--fps F] [--frames A:B] [--progress]";

/// "A:B" -> (A, B).
std::pair<int, int> parse_frames(const std::string& spec) {
  const auto colon = spec.find(':');
  auto parse = [&](const std::string& s) {
    try {
      size_t used = 0;
      const int v = std::stoi(s, &used);
      if (used != s.size()) throw std::invalid_argument("");
      return v;
    } catch (const std::exception&) {
      throw InvalidInput("option --frames: expected A:B (two integers), got '" + spec + "'");
    }
  };
  if (colon == std::string::npos) throw InvalidInput("option --frames: expected A:B (two integers), got '" + spec + "'");
  const int a = parse(spec.substr(0, colon)), b = parse(spec.substr(colon + 1));
  if (a > b) throw InvalidInput("option --frames: first frame " + std::to_string(a) + " is after the last " + std::to_string(b));
  return {a, b};
}

int run_export(const std::vector<std::string>& argv) {
  Args args(argv, {"progress"});
  args.allow_only({"output", "fps", "frames", "progress"});
  args.expect_positionals(1, kUsage);
  const auto out = args.get("output");
  if (!out) throw InvalidInput("missing -o OUT.(glb|gltf|fbx|obj|ply); usage: " + std::string(kUsage));
  const std::string ext = mesh_file_extension(*out);
  if (ext != "glb" && ext != "gltf" && ext != "fbx" && ext != "obj" && ext != "ply")
    throw InvalidInput("-o " + *out + ": expected a .glb, .gltf, .fbx, .obj or .ply file");
  const std::string project_path = args.positional()[0];

  ProjectLoadReport load_report;
  Project project = load_project(project_path, {}, &load_report);
  for (const std::string& w : load_report.warnings) std::fprintf(stderr, "zooworld-cli export: warning: %s\n", w.c_str());
  std::optional<AnimationClip> clip = project_animation(project, project_path);
  if (!clip) throw InvalidInput(project_path + ": the project has no animation to export");
  if (args.has("fps")) {
    clip->fps = args.number("fps", clip->fps);
    if (!(clip->fps > 0)) throw InvalidInput("option --fps: expected a positive number");
  }
  int first = clip->first_frame, last = clip->last_frame;
  if (auto f = args.get("frames")) std::tie(first, last) = parse_frames(*f);

  const bool show = args.has("progress");
  // Stages: rig 0-10 %, bake 10-80 %, write 80-100 %.
  auto stage = [show](double lo, double hi) -> ProgressCallback {
    if (!show) return {};
    return [lo, hi](double f, std::string_view s) { return print_progress(lo + (hi - lo) * f, std::string(s)); };
  };
  RigFromProjectReport rr;
  Rig rig = rig_from_project(project, stage(0.0, 0.1), {}, &rr);
  if (rr.weights_recomputed)
    std::fprintf(stderr, "zooworld-cli export: note: %s; bone-heat weights recomputed (%.0f ms)\n",
                 rr.stale_reason.c_str(), rr.weights_ms);
  const BakedClip baked = bake(rig, *clip, first, last, {}, stage(0.1, 0.8));
  const std::string name = std::filesystem::path(project_path).stem().string();
  const ExportScene scene =
      make_export_scene(rig, baked.frames, clip->fps, baked.first_frame, project.up, project.metres_per_unit, name);

  const ProgressCallback wp = stage(0.8, 1.0);
  if (ext == "glb" || ext == "gltf") {
    GltfOptions go;
    go.times_from_zero = first < 0;
    write_gltf(*out, scene, go, wp);
    std::printf("wrote %s (%d frames %d..%d at %g fps, %d bones)\n", out->c_str(), scene.frame_count(), first, last,
                clip->fps, scene.bone_count());
  } else if (ext == "fbx") {
    write_fbx(*out, scene, wp);
    std::printf("wrote %s (%d frames %d..%d at %g fps, %d bones)\n", out->c_str(), scene.frame_count(), first, last,
                clip->fps, scene.bone_count());
  } else {
    const std::vector<std::string> files = write_mesh_sequence(*out, scene, {}, wp);
    std::printf("wrote %zu files %s .. %s\n", files.size(), files.front().c_str(), files.back().c_str());
  }
  if (show) std::fprintf(stderr, "\n");
  return 0;
}

ZOO_COMMAND("export", "bake a project's animation and export it (glTF 2.0, FBX, mesh sequence)",
            "usage: " + std::string(kUsage) +
                "\n\n"
                "Loads PROJECT, bakes its animation (every frame posed in order from the clip's first frame,\n"
                "warm-started, 20 ARAP iterations per frame, 100 for the first: the same poses as the editor and\n"
                "`zooworld-cli pose PROJECT --frame N`) and writes:\n"
                "  .glb / .gltf   glTF 2.0 skinned mesh + baked animation (Y-up, metres; .gltf with a .bin beside it)\n"
                "  .fbx           binary FBX 7.4 skinned mesh + baked animation\n"
                "  .obj / .ply    one mesh per frame, OUT_0000.obj, OUT_0001.obj, ... (numbered by frame)\n"
                "Files are written atomically: on an error or Cancel no partial file is left.\n"
                "\noptions:\n"
                "  -o OUT           output file\n"
                "  --fps F          playback rate (default: the clip's)\n"
                "  --frames A:B     frame range to export (default: the clip's range)\n"
                "  --progress       progress bar on stderr\n",
            run_export);

}  // namespace
}  // namespace zoo::cli
