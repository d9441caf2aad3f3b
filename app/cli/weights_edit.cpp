#include "weights_edit.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/skeleton_edit.h"
#include "zoo/symmetry.h"
#include "zoo/weight_tools.h"

namespace zoo::cli {

namespace {

// Bones named by their child joint, comma-separated.
std::vector<int> bones_by_name(const Skeleton& skeleton, const std::string& list, const std::string& option) {
  std::vector<int> out;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    if (name.empty()) continue;
    const int j = skeleton.find(name);
    const int b = j >= 0 ? skeleton.bone_of_joint(j) : -1;
    if (b < 0)
      throw InvalidInput("option --" + option + ": '" + name + "' is not a bone (bones are named by their child joint" +
                         (j >= 0 ? "; it is the root" : "") + ")");
    out.push_back(b);
  }
  if (out.empty()) throw InvalidInput("option --" + option + ": no bone named");
  return out;
}

}  // namespace

const std::vector<std::string>& weight_tool_options() {
  static const std::vector<std::string> names = {"normalize",  "limit",  "clean",     "smooth",
                                                 "iterations", "mirror", "recompute", "lock"};
  return names;
}

bool has_weight_tools(const Args& args) {
  for (const std::string& n : weight_tool_options())
    if (n != "iterations" && n != "lock" && args.has(n)) return true;
  return false;
}

int run_weight_tools(const Args& args, const std::string& project_path) {
  if (args.has("iterations") && !args.has("smooth")) throw InvalidInput("option --iterations: only with --smooth");
  if (args.has("lock") && !has_weight_tools(args)) throw InvalidInput("option --lock: only with a weight tool");
  Project project = load_project(project_path);
  const Skeleton& skeleton = project.skeleton;
  const int nb = skeleton.bone_count();
  ProgressCallback progress;
  if (args.has("progress")) progress = [](double f, std::string_view s) { return print_progress(f, std::string(s)); };
  RigFromProjectReport rr;
  project.handles.clear();
  const Rig rig = rig_from_project(project, progress, {}, &rr);
  if (rr.weights_recomputed)
    std::fprintf(stderr, "zooworld-cli weights: note: %s; editing recomputed bone-heat weights\n",
                 rr.stale_reason.c_str());
  const Mesh& mesh = rig.surface();
  SkinWeights w = rig.weights();
  BoneLocks locked;
  if (const auto l = args.get("lock")) {
    locked.assign(static_cast<size_t>(nb), 0);
    for (int b : bones_by_name(skeleton, *l, "lock")) locked[b] = 1;
  }
  auto say = [](const WeightToolReport& r) { std::printf("%s\n", r.message.c_str()); };
  WeightToolReport r;
  if (const auto sel = args.get("recompute")) {
    w = recompute_bone_heat_for(mesh, skeleton, w, bones_by_name(skeleton, *sel, "recompute"), project.bone_heat,
                                locked, progress, &r);
    say(r);
  }
  if (const auto sm = args.get("smooth")) {
    const int iterations = args.integer("iterations", 4, 1);
    for (int b : bones_by_name(skeleton, *sm, "smooth")) {
      w = smooth_bone_weights(mesh, w, nb, b, iterations, 0.5, locked, &r);
      say(r);
    }
  }
  if (const auto side = args.get("mirror")) {
    if (*side != "left" && *side != "right")
      throw InvalidInput("option --mirror: '" + *side + "' is not left or right (the side copied onto the other)");
    SymmetryOptions so;
    so.up = up_vector(project.up);
    const SymmetryPlane plane = find_symmetry_plane(mesh, so);
    const auto left = left_from_labels(skeleton, plane);
    if (!left)
      throw InvalidInput("option --mirror: the skeleton has no .L / .R joint pair to tell its left from its right");
    if (!(std::abs(left->dot(plane.normal)) > 1e-3 * skeleton.scale()))
      throw InvalidInput(
          "option --mirror: the mesh's symmetry plane does not separate the skeleton's .L and .R joints");
    const int left_sign = left->dot(plane.normal) > 0 ? 1 : -1;
    w = mirror_weights(mesh, skeleton, w, plane, *side == "left" ? left_sign : -left_sign, locked, -1, &r);
    say(r);
  }
  if (args.has("clean")) {
    w = clean_weights(w, nb, args.number("clean", 0.01), locked, &r);
    say(r);
  }
  if (args.has("limit")) {
    const int k = args.integer("limit", w.influences, 1);
    if (k > kMaxInfluences) throw InvalidInput("option --limit: " + std::to_string(k) + " is out of range (1..8)");
    w = limit_influences(w, nb, k, locked, &r);
    say(r);
  }
  if (args.has("normalize")) {
    w = normalize_weights(w, nb, locked, &r);
    say(r);
  }
  project.bone_heat.influences = w.influences;
  set_project_weights(project, std::move(w), WeightsSource::Imported, mesh);
  save_project(project_path, project);
  std::printf("saved     %s (weights edited: source imported)\n", project_path.c_str());
  return 0;
}

}  // namespace zoo::cli
