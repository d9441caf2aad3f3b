// zooworld-cli weights PROJECT --export attachment.out | --import attachment.out: the project's skin weights
// in Pinocchio's attachment.out format.
#include <cstdio>
#include <filesystem>
#include <string>

#include "command.h"
#include "weights_edit.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/skin_weights.h"

namespace zoo::cli {
namespace {

const char* kUsage =
    "zooworld-cli weights PROJECT (--export attachment.out | --import attachment.out [--influences K] | TOOLS)";

int run_weights(const std::vector<std::string>& argv) {
  Args args(argv, {"progress", "normalize"});
  std::vector<std::string> allowed = {"export", "import", "influences", "progress"};
  for (const std::string& t : weight_tool_options()) allowed.push_back(t);
  args.allow_only(allowed);
  args.expect_positionals(1, kUsage);
  const auto exp = args.get("export");
  const auto imp = args.get("import");
  if (has_weight_tools(args)) {
    if (exp || imp)
      throw InvalidInput("weight tools cannot be combined with --export / --import; usage: " + std::string(kUsage));
    return run_weight_tools(args, args.positional()[0]);
  }
  if (exp.has_value() == imp.has_value())
    throw InvalidInput(std::string(exp ? "give only one of --export and --import" : "missing --export or --import") +
                       "; usage: " + kUsage);
  if (args.has("influences") && !imp) throw InvalidInput("option --influences: only with --import");
  const std::string project_path = args.positional()[0];

  ProjectLoadReport load_report;
  ProjectLoadOptions lo;
  lo.ignore_damaged_weights = imp.has_value();  // importing replaces them anyway
  Project project = load_project(project_path, lo, &load_report);
  for (const std::string& w : load_report.warnings)
    std::fprintf(stderr, "zooworld-cli weights: warning: %s\n", w.c_str());
  const int bones = project.skeleton.bone_count();

  if (exp) {
    std::error_code ec;
    std::vector<std::string> own_files = weights_sidecar_files(project_path);
    own_files.push_back(project_path);
    own_files.push_back(project.mesh_path);
    for (const std::string& own : own_files)
      if (std::filesystem::exists(*exp, ec) && std::filesystem::equivalent(*exp, own, ec))
        throw InvalidInput("--export " + *exp + " would overwrite " + own);
    // The weights a rig of this project uses: the cached ones, or recomputed if they are stale.
    ProgressCallback progress;
    if (args.has("progress")) progress = [](double f, std::string_view s) { return print_progress(f, std::string(s)); };
    project.handles.clear();
    RigFromProjectReport rr;
    const Rig rig = rig_from_project(project, progress, {}, &rr);
    if (rr.weights_recomputed)
      std::fprintf(stderr, "zooworld-cli weights: note: %s; exporting recomputed bone-heat weights\n",
                   rr.stale_reason.c_str());
    write_attachment(*exp, rig.weights(), bones);
    std::printf("exported  %d vertices x %d bones to %s\n", rig.weights().vertex_count(), bones, exp->c_str());
    return 0;
  }

  const int k = args.integer("influences", project.bone_heat.influences, 1);
  if (k > kMaxInfluences)
    throw InvalidInput("option --influences: " + std::to_string(k) + " is out of range (1.." +
                       std::to_string(kMaxInfluences) + ")");
  const Mesh surface = read_mesh(project.mesh_path);
  SkinWeights w = read_attachment(*imp, surface.vertex_count(), bones, k);
  set_project_weights(project, std::move(w), WeightsSource::Imported, surface);
  save_project(project_path, project);
  std::printf("imported  %d vertices x %d bones (%d influences kept per vertex) from %s into %s\n",
              surface.vertex_count(), bones, k, imp->c_str(), project_path.c_str());
  return 0;
}

ZOO_COMMAND("weights", "export or import a project's skin weights as Pinocchio's attachment.out",
            "usage: " + std::string(kUsage) +
                "\n\n"
                "attachment.out (Pinocchio, the original prototype): one line per mesh vertex, in vertex order, with\n"
                "one weight per bone in bone order (bones numbered by their child joint, in joint order).\n"
                "\n  --export FILE      write the project's weights (recomputed first if the cached ones are stale)\n"
                "  --import FILE      replace the project's cached weights by the file's (the K largest per vertex,\n"
                "                     renormalised) and save the project atomically; the file must have one line\n"
                "                     per mesh vertex and one column per bone\n"
                "  --influences K     with --import: influences kept per vertex (default: the project's)\n"
                "  --progress         progress bar on stderr if weights must be recomputed for --export\n"
                "\nTOOLS (zoo/weight_tools.h; applied in this order, then the project is saved, its weights marked\n"
                "edited; bones are named by their child joint, lists comma-separated):\n"
                "  --recompute BONES  bone heat for these bones only, the others rescaled to make room\n"
                "  --smooth BONES     smooth these bones' weights over the surface (--iterations N, default 4)\n"
                "  --mirror SIDE      copy the left or right side's weights onto the other (.L <-> .R twins)\n"
                "  --clean EPS        drop influences below EPS and renormalise\n"
                "  --limit K          at most K influences per vertex\n"
                "  --normalize        every vertex sums to 1\n"
                "  --lock BONES       these bones' weights are never changed by the tools above\n"
                "\nExit status: 0 on success, 1 on bad input (the message names the file, line and fault).\n",
            run_weights);

}  // namespace
}  // namespace zoo::cli
