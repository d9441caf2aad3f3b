// zooworld-cli rig MESH --skeleton SKELETON [options] -o PROJECT.zoo: rigs an animal in one command
// (pseudo mesh, bone-heat weights) and writes the project with its weights sidecar.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "command.h"
#include "zoo/auto_skeleton.h"
#include "zoo/bone_heat.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/rig.h"
#include "zoo/skeleton_io.h"
#include "zoo/util.h"

namespace zoo::cli {
namespace {

const char* kUsage =
    "zooworld-cli rig MESH --skeleton SKELETON|auto [--delta D] [--influences K] [--skinning lbs|dqs] [--up AXIS] "
    "-o PROJECT.zoo [--progress] [--stats]";

int run_rig(const std::vector<std::string>& argv) {
  Args args(argv, {"stats", "progress"});
  args.allow_only(
      {"skeleton", "delta", "influences", "skinning", "up", "metres-per-unit", "output", "progress", "stats"});
  args.expect_positionals(1, kUsage);
  const auto skeleton_path = args.get("skeleton");
  const auto out = args.get("output");
  if (!skeleton_path) throw InvalidInput("missing --skeleton SKELETON; usage: " + std::string(kUsage));
  if (!out) throw InvalidInput("missing -o PROJECT.zoo; usage: " + std::string(kUsage));
  const std::string mesh_path = args.positional()[0];
  const bool automatic = *skeleton_path == "auto";
  // The save writes OUT and OUT.CHECKSUM.weights and removes OUT's other sidecars (weights_sidecar_files).
  std::vector<std::string> written = weights_sidecar_files(*out);
  written.push_back(*out);
  for (const std::string& input : {mesh_path, automatic ? mesh_path : *skeleton_path})
    for (const std::string& w : written)
      if (same_file(input, w))
        throw InvalidInput("-o " + *out + " would overwrite the input " + input + " (a project is written as " + *out +
                           " and " + *out + ".CHECKSUM.weights, replacing " + w + ")");

  RigOptions opt;
  opt.pseudo.delta = args.number("delta", 0.0);
  if (args.has("delta") && !(opt.pseudo.delta > 0))
    throw InvalidInput("option --delta: must be > 0, got " + *args.get("delta"));
  opt.weights.influences = args.integer("influences", 4, 1);
  if (opt.weights.influences > kMaxInfluences)
    throw InvalidInput("option --influences: " + std::to_string(opt.weights.influences) + " is out of range (1.." +
                       std::to_string(kMaxInfluences) + ")");
  opt.skinning = parse_skinning_method(args.get_or("skinning", "lbs"));
  // Any signed axis: the project stores it, the exporters convert from it.
  const std::string up_name = args.get_or("up", "y");
  const UpAxis up = up_axis_of(parse_signed_axis("up", up_name));
  const double metres = args.number("metres-per-unit", 1.0);
  if (!(metres > 0)) throw InvalidInput("option --metres-per-unit: must be > 0");
  const bool show_progress = args.has("progress");

  const auto t0 = std::chrono::steady_clock::now();
  auto t = t0;
  Mesh mesh = read_mesh(mesh_path);
  double read_ms = ms_since(t);
  double auto_skeleton_ms = 0;
  Skeleton skeleton;
  if (automatic) {
    t = std::chrono::steady_clock::now();
    AutoSkeletonOptions ao;
    ao.up = up_vector(up);
    ProgressCallback ap;
    if (show_progress) ap = [](double f, std::string_view stage) { return print_progress(f, std::string(stage)); };
    AutoSkeletonResult res;
    try {
      res = auto_skeleton(mesh, ao, ap);
    } catch (const NoBodyPlan& e) {
      throw InvalidInput(mesh_path + ": " + e.what() + " (make one with `zooworld-cli skeleton --template NAME`)");
    }
    if (show_progress) std::fputc('\n', stderr);
    std::fprintf(stderr, "zooworld-cli rig: automatic skeleton: %d joints; %s\n", res.skeleton.joint_count(),
                 res.message.c_str());
    if (res.suggested_up)
      std::fprintf(stderr, "zooworld-cli rig: warning: the legs point down along %s; the project keeps --up %s\n",
                   axis_name(-*res.suggested_up).c_str(), up_name.c_str());
    skeleton = std::move(res.skeleton);
    auto_skeleton_ms = ms_since(t);
  } else {
    t = std::chrono::steady_clock::now();
    skeleton = read_skeleton(*skeleton_path);
    read_ms += ms_since(t);
  }
  if (skeleton.bone_count() < 1) throw InvalidInput(*skeleton_path + ": the skeleton has no bone (one joint only)");

  // A skeleton in other units or another place than the mesh rigs nothing useful: say so.
  {
    const Vec3 lo = mesh.V.colwise().minCoeff().transpose(), hi = mesh.V.colwise().maxCoeff().transpose();
    const Vec3 pad = 0.05 * (hi - lo);
    int outside = 0;
    for (const Joint& j : skeleton.joints())
      if (((j.position - (lo - pad)).array() < 0).any() || ((j.position - (hi + pad)).array() > 0).any()) ++outside;
    if (outside * 2 > skeleton.joint_count())
      std::fprintf(stderr,
                   "zooworld-cli rig: warning: %d of %d joints of %s lie outside the bounding box of %s (other "
                   "units or another up axis?)\n",
                   outside, skeleton.joint_count(), skeleton_path->c_str(), mesh_path.c_str());
  }

  t = std::chrono::steady_clock::now();
  PseudoMesh pm = [&] {
    try {  // a skeleton without bones, a zero-length bone: the skeleton file's fault
      return build_pseudo_mesh(skeleton, opt.pseudo);
    } catch (const InvalidInput& e) {
      throw InvalidInput(*skeleton_path + ": " + e.what());
    }
  }();
  const double pseudo_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  BoneHeatStats heat;
  ProgressCallback progress;
  if (show_progress) progress = [](double f, std::string_view stage) { return print_progress(f, std::string(stage)); };
  SkinWeights w = compute_bone_heat_weights(mesh, skeleton, opt.weights, progress, &heat);
  if (show_progress) print_progress(1.0, "weights done");
  if (!heat.message.empty()) std::fprintf(stderr, "zooworld-cli rig: note: %s\n", heat.message.c_str());
  const double weights_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  const int vertices = mesh.vertex_count(), faces = mesh.face_count();
  const double delta = pm.delta;
  const int pseudo_vertices = pm.mesh.vertex_count();
  Rig rig = Rig::assemble(std::move(mesh), std::move(skeleton), std::move(pm), std::move(w), opt);
  const Project project = project_from_rig(rig, mesh_path, up, metres);
  const double assemble_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  const std::string sidecar = save_project(*out, project);
  const double save_ms = ms_since(t);
  const double total_ms = ms_since(t0);

  const Skeleton& sk = rig.skeleton();
  if (args.has("stats")) {
    nlohmann::ordered_json j;
    j["mesh"] = mesh_path;
    j["skeleton"] = *skeleton_path;
    j["project"] = *out;
    j["vertices"] = vertices;
    j["faces"] = faces;
    j["joints"] = sk.joint_count();
    j["bones"] = sk.bone_count();
    j["influences"] = opt.weights.influences;
    j["delta"] = delta;
    j["pseudo_vertices"] = pseudo_vertices;
    j["read_ms"] = read_ms;
    j["auto_skeleton_ms"] = auto_skeleton_ms;
    j["pseudo_ms"] = pseudo_ms;
    j["weights_ms"] = weights_ms;
    j["assemble_ms"] = assemble_ms;
    j["save_ms"] = save_ms;
    j["total_ms"] = total_ms;
    j["visibility_ms"] = heat.seconds_visibility * 1000;
    j["factor_ms"] = heat.seconds_factor * 1000;
    j["solve_ms"] = heat.seconds_solve * 1000;
    j["components"] = heat.components;
    j["vertices_seeing_no_bone"] = heat.vertices_seeing_no_bone;
    j["fallback_vertices"] = heat.fallback_vertices + heat.fallback_component_vertices;
    j["loose_islands"] = heat.loose_islands;
    j["unweighted_bones"] = heat.unweighted_bones.size();
    j["bone_heat_message"] = heat.message;
    std::cout << j.dump() << "\n";
  } else {
    std::printf("rigged    %s: %d vertices, %d faces\n", mesh_path.c_str(), vertices, faces);
    std::printf("skeleton  %s: %d joints, %d bones (pseudo mesh: %d vertices, delta %.6g)\n", skeleton_path->c_str(),
                sk.joint_count(), sk.bone_count(), pseudo_vertices, delta);
    std::printf("weights   bone heat, %d influences per vertex, %.0f ms\n", opt.weights.influences, weights_ms);
    std::printf("wrote     %s and %s\n", out->c_str(), sidecar.c_str());
  }
  return 0;
}

ZOO_COMMAND("rig", "rig a mesh with a skeleton (pseudo mesh + bone-heat weights) into a .zoo project",
            "usage: " + std::string(kUsage) +
                "\n\n"
                "Reads MESH (.off .obj .ply .stl or anything Assimp reads) and SKELETON (the original's text\n"
                "format `index name x y z parentName`, or Pinocchio's skeleton.out; joints in mesh coordinates),\n"
                "builds the pseudo mesh and the bone-heat skin weights and writes the project PROJECT.zoo (JSON,\n"
                "mesh path relative to the project's folder) with its weights cache beside it\n"
                "(PROJECT.zoo.CHECKSUM.weights, docs/project_format.md). Pose it with `zooworld-cli pose`.\n"
                "\noptions:\n"
                "  --skeleton FILE|auto   the skeleton (required); `auto`: the automatic skeleton of MESH\n"
                "                         (as `zooworld-cli skeleton` makes it, with --up)\n"
                "  -o PROJECT.zoo         the project to write (required; replaced atomically)\n"
                "  --delta D              pseudo-mesh box half-diagonal (> 0); default: a quarter of the mean\n"
                "                         bone length\n"
                "  --influences K         bones per vertex, 1..8 (default 4)\n"
                "  --skinning lbs|dqs     linear blend or dual-quaternion skinning (default lbs)\n"
                "  --up y|z               the mesh's up axis, stored in the project for exporters (default y;\n"
                "                         +y, +z too; -y, x, ... are refused: projects store y or z up only,\n"
                "                         `zooworld-cli skeleton --up -y` takes any signed axis)\n"
                "  --metres-per-unit M    the mesh's unit in metres, for exporters (default 1)\n"
                "  --progress             progress bar on stderr while the weights are computed\n"
                "  --stats                print one JSON line: counts and the time of each stage (read_ms,\n"
                "                         pseudo_ms, weights_ms, assemble_ms, save_ms, total_ms, ...)\n"
                "\nExit status: 0 on success, 1 on bad input (the message names the file and the fault).\n",
            run_rig);

}  // namespace
}  // namespace zoo::cli
