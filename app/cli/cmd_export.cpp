// zooworld-cli export PROJECT -o OUT.(glb|gltf|fbx|obj|ply) [--fps F] [--frames A:B] [--progress]: bakes the
// project's animation and writes it as glTF 2.0, FBX or a baked mesh sequence: a thin caller of
// zoo::export_project_animation (zoo/export_project.h), the same export as the editor's File > Export.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "command.h"
#include "zoo/error.h"
#include "zoo/frame_limits.h"
#include "zoo/export_project.h"
#include "zoo/project.h"
#include "zoo/util.h"

namespace zoo::cli {
namespace {

const char* kUsage =
    "zooworld-cli export PROJECT -o OUT.(glb|gltf|fbx|obj|ply|pc2) [--fps F] [--frames A:B] [--refine N] "
    "[--progress] [--stats]";

/// "A:B" -> (A, B), each a whole number, within zoo/frame_limits.h's bounds.
std::pair<int, int> parse_frames(const std::string& spec) {
  const auto colon = spec.find(':');
  auto fail = [&] {
    return InvalidInput("option --frames: expected A:B (two whole numbers), got '" + spec.substr(0, 40) + "'");
  };
  auto parse = [&](const std::string& s) {
    try {
      size_t used = 0;
      const long long v = std::stoll(s, &used);
      if (used != s.size()) throw fail();
      return v;
    } catch (const InvalidInput&) {
      throw;
    } catch (const std::exception&) {  // not a number, or beyond 64 bits
      throw fail();
    }
  };
  if (colon == std::string::npos) throw fail();
  const long long a = parse(spec.substr(0, colon)), b = parse(spec.substr(colon + 1));
  check_frame_range(a, b, "option --frames");
  return {static_cast<int>(a), static_cast<int>(b)};
}

int run_export(const std::vector<std::string>& argv) {
  const auto t0 = std::chrono::steady_clock::now();
  Args args(argv, {"progress", "stats"});
  args.allow_only({"output", "fps", "frames", "progress", "refine", "stats"});
  args.expect_positionals(1, kUsage);
  const auto out = args.get("output");
  if (!out) throw InvalidInput("missing -o OUT.(glb|gltf|fbx|obj|ply); usage: " + std::string(kUsage));
  const std::optional<ExportFormat> format = export_format_from_path(*out);
  if (!format) throw InvalidInput("-o " + *out + ": expected a .glb, .gltf, .fbx, .obj, .ply or .pc2 file");
  const std::string project_path = args.positional()[0];

  ExportOptions options;
  options.format = *format;
  options.path = *out;
  const bool refine_given = args.has("refine");
  options.refine_iterations = args.integer("refine", 0, 0);
  if (options.refine_iterations > 0 && !stores_surfaces(options.format))
    std::fprintf(stderr,
                 "zooworld-cli export: note: --refine changes stored surfaces only (.obj, .ply, .pc2); "
                 "a glTF / FBX file stays skinned\n");
  if (args.has("fps")) {
    options.fps = args.number("fps", 0);
    if (!(*options.fps > 0)) throw InvalidInput("option --fps: expected a positive number");
  }
  if (auto f = args.get("frames")) {
    const auto [a, b] = parse_frames(*f);
    options.first_frame = a;
    options.last_frame = b;
  }

  ProjectLoadReport load_report;
  const Project project = load_project(project_path, {}, &load_report);
  const double load_ms = ms_since(t0);
  for (const std::string& w : load_report.warnings)
    std::fprintf(stderr, "zooworld-cli export: warning: %s\n", w.c_str());
  // Without --refine, the project's refinement setting ("refine" in the file) decides.
  if (!refine_given && project.refine_surface && stores_surfaces(options.format))
    options.refine_iterations = project.refine_iterations;

  // The same export as the editor's File > Export (zoo/export_project.h): rig 0-10 %, bake, write.
  const bool show = args.has("progress");
  ProgressCallback progress;
  if (show) progress = [](double f, std::string_view s) { return print_progress(f, std::string(s)); };
  const ExportReport rep = export_project_animation(project, project_path, options, progress);
  if (show) std::fprintf(stderr, "\n");
  if (rep.weights_recomputed)
    std::fprintf(stderr, "zooworld-cli export: note: %s; bone-heat weights recomputed\n", rep.stale_reason.c_str());
  if (options.format == ExportFormat::PointCache)
    std::printf("wrote %s (%d frames %d..%d, rest mesh %s)\n", rep.files.back().c_str(), rep.frame_count,
                rep.first_frame, rep.last_frame, rep.files.front().c_str());
  else if (is_mesh_sequence(options.format))
    std::printf("wrote %zu files %s .. %s\n", rep.files.size(), rep.files.front().c_str(), rep.files.back().c_str());
  else
    std::printf("wrote %s (%d frames %d..%d at %g fps, %d bones)\n", out->c_str(), rep.frame_count, rep.first_frame,
                rep.last_frame, rep.fps, rep.bone_count);
  if (args.has("stats")) {
    nlohmann::json j;
    j["load_ms"] = load_ms;  // the project and its weights sidecar
    j["rig_ms"] = rep.rig_ms;
    j["bake_ms"] = rep.bake_ms;  // every frame posed (a looping clip's settle passes included)
    j["scene_ms"] = rep.scene_ms;
    j["write_ms"] = rep.write_ms;
    j["total_ms"] = ms_since(t0);
    j["frames"] = rep.frame_count;
    j["bones"] = rep.bone_count;
    j["vertices"] = rep.vertex_count;
    std::cout << j.dump() << "\n";
  }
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
                "  .pc2           point cache of every frame's surface + the rest mesh OUT.obj beside it\n"
                "                 (Blender: import the .obj, add a Mesh Cache modifier reading the .pc2)\n"
                "Files are written atomically: on an error or Cancel no partial file is left.\n"
                "\noptions:\n"
                "  -o OUT           output file\n"
                "  --fps F          playback rate (default: the clip's)\n"
                "  --frames A:B     frame range to export (default: the clip's range)\n"
                "  --refine N       refine the stored surfaces (.obj, .ply, .pc2) by N whole-surface ARAP\n"
                "                   iterations per frame (docs/arap.md); glTF / FBX stay skinned (default:\n"
                "                   the project's \"refine\" setting, off when it has none)\n"
                "  --progress       progress bar on stderr\n"
                "  --stats          print one JSON line: load_ms, rig_ms, bake_ms, scene_ms, write_ms,\n"
                "                   total_ms (wall), frames, bones, vertices\n",
            run_export);

}  // namespace
}  // namespace zoo::cli
