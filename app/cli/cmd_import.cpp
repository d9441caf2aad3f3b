// zooworld-cli import FILE.(glb|gltf|fbx|dae) -o PROJECT.zoo: a rigged asset (mesh, armature, skin weights,
// animation) as a project that poses at once (zoo/rig_import.h, docs/import.md).
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "command.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig_import.h"
#include "zoo/util.h"

namespace zoo::cli {
namespace {

const char* kUsage =
    "zooworld-cli import FILE.(glb|gltf|fbx|dae) -o PROJECT.zoo [--mesh MESH.(off|obj|ply)] [--influences K] "
    "[--no-animation] [--force] [--stats]";

int run_import(const std::vector<std::string>& argv) {
  Args args(argv, {"no-animation", "force", "stats"});
  args.allow_only({"output", "mesh", "influences", "no-animation", "force", "stats"});
  args.expect_positionals(1, kUsage);
  const std::string input = args.positional()[0];
  const auto out = args.get("output");
  if (!out) throw InvalidInput("missing -o PROJECT.zoo; usage: " + std::string(kUsage));
  const std::string mesh_path = args.get_or("mesh", std::filesystem::path(*out).replace_extension(".off").string());
  if (same_file(mesh_path, *out)) throw InvalidInput("--mesh " + mesh_path + " is the project file itself");
  std::vector<std::string> written = weights_sidecar_files(*out);
  written.push_back(*out);
  written.push_back(mesh_path);
  for (const std::string& w : written)
    if (same_file(input, w))
      throw InvalidInput("the import would overwrite its input " + input + " (writing " + w + ")");
  std::error_code ec;
  if (!args.has("force") && std::filesystem::exists(mesh_path, ec))
    throw InvalidInput("the mesh file " + mesh_path + " exists (give --force to replace it, or --mesh another path)");

  RigImportOptions opt;
  opt.influences = args.integer("influences", opt.influences, 1);
  if (opt.influences > kMaxInfluences)
    throw InvalidInput("option --influences: " + std::to_string(opt.influences) + " is out of range (1.." +
                       std::to_string(kMaxInfluences) + ")");
  opt.animation = !args.has("no-animation");

  auto t = std::chrono::steady_clock::now();
  const RigImport imported = import_rigged(input, opt);
  const double import_ms = ms_since(t);
  t = std::chrono::steady_clock::now();
  write_mesh(mesh_path, imported.surface);
  // The project's fingerprint is of the mesh as read back (the writers keep every double exactly; checked).
  const Mesh reread = read_mesh(mesh_path);
  if (reread.V != imported.surface.V || reread.F != imported.surface.F)
    throw IoError(mesh_path + ": the mesh did not read back as written (use .off, .obj or .ply)");
  const Project project = project_from_import(imported, mesh_path);
  save_project(*out, project);
  const double write_ms = ms_since(t);

  const RigImportReport& r = imported.report;
  for (const std::string& w : r.warnings) std::fprintf(stderr, "zooworld-cli import: warning: %s\n", w.c_str());
  std::printf("imported  %s (%s): %d vertices, %d triangles, %d joints (%d bones in the file", input.c_str(),
              r.format.c_str(), imported.surface.vertex_count(), static_cast<int>(imported.surface.F.rows()),
              imported.skeleton.joint_count(), r.file_bones);
  if (r.connector_bones) std::printf(", %d connector bones added", r.connector_bones);
  if (r.guessed_tails) std::printf(", %d leaf tails guessed", r.guessed_tails);
  std::printf("), %d influences per vertex", imported.weights.influences);
  if (imported.clip)
    std::printf(", animation of %d frames at %g fps", imported.clip->frame_count(), imported.clip->fps);
  std::printf("\nwrote     %s and %s (up %s, %g m per unit)\n", out->c_str(), mesh_path.c_str(),
              up_axis_name(imported.up), imported.metres_per_unit);
  if (args.has("stats")) {
    nlohmann::json j;
    j["import_ms"] = import_ms;
    j["write_ms"] = write_ms;
    j["vertices"] = imported.surface.vertex_count();
    j["joints"] = imported.skeleton.joint_count();
    j["file_bones"] = r.file_bones;
    j["connector_bones"] = r.connector_bones;
    j["guessed_tails"] = r.guessed_tails;
    j["dropped_influences"] = r.dropped_influences;
    j["unweighted_vertices"] = r.unweighted_vertices;
    j["frames"] = imported.clip ? imported.clip->frame_count() : 0;
    std::cout << j.dump() << "\n";
  }
  return 0;
}

ZOO_COMMAND(
    "import", "import a rigged glTF / FBX / Collada asset (mesh, armature, weights, animation) as a project",
    "usage: " + std::string(kUsage) +
        "\n\n"
        "Reads the skinned mesh, its armature (joint names, hierarchy, rest positions from the bind pose), its\n"
        "skin weights and its first animation, and writes a project that poses at once: PROJECT.zoo, its\n"
        "weights sidecar (imported weights) and the mesh. The animation becomes keys of every joint, one per\n"
        "frame at the file's frame rate (positions, and rotations of the joints with child bones). The file's\n"
        "up axis and unit are kept and recorded in the project (FBX: UpAxis, UnitScaleFactor). See docs/import.md.\n"
        "\n  -o PROJECT.zoo     the project to write\n"
        "  --mesh FILE        where to write the surface (default PROJECT.off)\n"
        "  --influences K     influences kept per vertex, the K largest renormalised (default 4)\n"
        "  --no-animation     leave the file's animation out\n"
        "  --force            replace an existing mesh file\n"
        "  --stats            print one JSON line: import_ms, write_ms, vertices, joints, ...\n"
        "\nExit status: 0 on success, 1 on bad input (the message names the file and the fault).\n",
    run_import);

}  // namespace
}  // namespace zoo::cli
