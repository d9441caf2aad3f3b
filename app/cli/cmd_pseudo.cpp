// zooworld-cli pseudo SKELETON [--delta D] [--bone-delta JOINT=D ...] [--match FILE] -o PSEUDO.off [--json]:
// builds the pseudo mesh of a skeleton and writes it with its match file.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "command.h"
#include "zoo/error.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/skeleton_io.h"

namespace zoo::cli {
namespace {

const char* kUsage =
    "zooworld-cli pseudo SKELETON [--delta D] [--bone-delta JOINT=D ...] [--match FILE] -o PSEUDO.off [--json]";

std::string default_match_path(const std::string& out) {
  std::filesystem::path p(out);
  p.replace_extension(".match");
  return p.string();
}

int run_pseudo(const std::vector<std::string>& argv) {
  Args args(argv, {"json"});
  args.allow_only({"delta", "bone-delta", "match", "output", "json"});
  args.expect_positionals(1, kUsage);
  const auto out = args.get("output");
  if (!out) throw InvalidInput("missing -o PSEUDO.off; usage: " + std::string(kUsage));
  const std::string skeleton_path = args.positional()[0];
  const std::string match_path = args.get_or("match", default_match_path(*out));
  if (std::filesystem::path(match_path) == std::filesystem::path(*out))
    throw InvalidInput("--match " + match_path + " is the same file as -o");

  const Skeleton skeleton = read_skeleton(skeleton_path);
  PseudoMeshOptions opt;
  opt.delta = args.number("delta", 0.0);
  if (args.has("delta") && !(opt.delta > 0))
    throw InvalidInput("option --delta: must be > 0, got " + *args.get("delta"));
  for (const std::string& spec : args.all("bone-delta")) {
    const auto eq = spec.rfind('=');
    if (eq == std::string::npos || eq == 0)
      throw InvalidInput("option --bone-delta: expected JOINT=D (the bone ending at JOINT), got '" + spec + "'");
    const std::string joint = spec.substr(0, eq), value = spec.substr(eq + 1);
    const int j = skeleton.find(joint);
    if (j < 0) throw InvalidInput("option --bone-delta: " + skeleton_path + " has no joint '" + joint + "'");
    const int b = skeleton.bone_of_joint(j);
    if (b < 0) throw InvalidInput("option --bone-delta: joint '" + joint + "' is the root; no bone ends there");
    double d = 0;
    try {
      size_t used = 0;
      d = std::stod(value, &used);
      if (used != value.size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw InvalidInput("option --bone-delta: '" + value + "' is not a number (in '" + spec + "')");
    }
    if (!(d > 0) || !std::isfinite(d))
      throw InvalidInput("option --bone-delta: delta for '" + joint + "' must be finite and > 0, got " + value);
    opt.bone_delta[b] = d;
  }

  const PseudoMesh pm = [&] {
    try {  // a skeleton without bones, a zero-length bone: the skeleton file's fault
      return build_pseudo_mesh(skeleton, opt);
    } catch (const InvalidInput& e) {
      throw InvalidInput(skeleton_path + ": " + e.what());
    }
  }();
  write_pseudo_mesh(*out, match_path, pm);

  if (args.has("json")) {
    nlohmann::ordered_json j;
    j["skeleton"] = skeleton_path;
    j["joints"] = skeleton.joint_count();
    j["bones"] = skeleton.bone_count();
    j["delta"] = pm.delta;
    j["vertices"] = pm.mesh.vertex_count();
    j["faces"] = pm.mesh.face_count();
    j["mesh"] = *out;
    j["match"] = match_path;
    std::cout << j.dump() << "\n";
  } else {
    std::printf("skeleton  %s: %d joints, %d bones\n", skeleton_path.c_str(), skeleton.joint_count(),
                skeleton.bone_count());
    std::printf("delta     %.6g%s\n", pm.delta,
                args.has("delta") ? "" : " (default: a quarter of the mean bone length)");
    std::printf("vertices  %d\n", pm.mesh.vertex_count());
    std::printf("faces     %d\n", pm.mesh.face_count());
    std::printf("wrote     %s and %s\n", out->c_str(), match_path.c_str());
  }
  return 0;
}

ZOO_COMMAND("pseudo", "build the pseudo mesh (δ-boxes joined at joints) of a skeleton, write it and its match file",
            "usage: " + std::string(kUsage) +
                "\n\n"
                "Reads SKELETON (the original's text format `index name x y z parentName`, with or without its\n"
                "header line, or Pinocchio's skeleton.out `index x y z parentIndex`; detected from the content),\n"
                "builds its pseudo mesh and writes it to PSEUDO (.off, .obj or .ply). Each bone becomes a box of\n"
                "cross-section diagonal 2*delta; every joint has a centre vertex exactly at the joint (its control\n"
                "point) with rings of 4 vertices around it shared by the bones that meet there; branches are joined\n"
                "at the joint's centre, so the pseudo mesh is one connected piece (docs/pseudo_mesh.md).\n"
                "Vertex j of the pseudo mesh is joint j (joints in ascending file index).\n"
                "\nThe match file (the original's format) is written beside PSEUDO with the extension .match\n"
                "(bear_pseudo.off -> bear_pseudo.match) unless --match is given: first line the number of joints,\n"
                "then one `jointIndex vertexIndex` line per joint.\n"
                "\nPrints the joint, bone, vertex and face counts and delta.\n"
                "\noptions:\n"
                "  -o PSEUDO.off          output pseudo mesh (required)\n"
                "  --delta D              box half-diagonal for every bone (> 0); default: a quarter of the\n"
                "                         mean bone length\n"
                "  --bone-delta JOINT=D   delta for the bone ending at JOINT (repeatable; JOINT as named in\n"
                "                         the skeleton file, e.g. --bone-delta \"shin.L=0.06\")\n"
                "  --match FILE           where to write the match file\n"
                "  --json                 print one JSON object (joints, bones, delta, vertices, faces, files)\n"
                "  --help                 this text\n"
                "\nExit status: 0 on success, 1 on a malformed skeleton (message names file:line and the fault),\n"
                "a bad option or a failed write.\n",
            run_pseudo);

}  // namespace
}  // namespace zoo::cli
