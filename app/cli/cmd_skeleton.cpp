// zooworld-cli skeleton MESH -o SKELETON.txt: the automatic skeleton (or a fitted template) of a bare mesh.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "command.h"
#include "zoo/auto_skeleton.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/skeleton_io.h"
#include "zoo/skeleton_template.h"

namespace zoo::cli {
namespace {

const char* kUsage =
    "zooworld-cli skeleton MESH [--up AXIS] [--forward AXIS] [--template NAME | --fallback NAME] [--trust-up] "
    "[--target-vertices N] -o SKELETON.txt [--stats] [--progress]";

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Vec3 parse_axis(const std::string& option, const std::string& value) {
  const SignedAxis a = parse_signed_axis(option, value);
  return static_cast<double>(a.sign) * Vec3::Unit(a.axis);
}

SkeletonTemplate parse_template(const std::string& option, const std::string& value) {
  const auto t = parse_skeleton_template(value);
  if (!t)
    throw InvalidInput("option --" + option + ": '" + value +
                       "' is not a template (quadruped, quadruped-no-tail, biped, bird, chain)");
  return *t;
}

int run_skeleton(const std::vector<std::string>& argv) {
  Args args(argv, {"stats", "progress", "trust-up"});
  args.allow_only(
      {"up", "forward", "template", "fallback", "trust-up", "target-vertices", "output", "stats", "progress"});
  args.expect_positionals(1, kUsage);
  const auto out = args.get("output");
  if (!out) throw InvalidInput("missing -o SKELETON.txt; usage: " + std::string(kUsage));
  const std::string mesh_path = args.positional()[0];
  AutoSkeletonOptions opt;
  opt.up = parse_axis("up", args.get_or("up", "y"));
  if (args.has("forward")) {
    opt.forward = parse_axis("forward", *args.get("forward"));
    if (std::abs(opt.forward.dot(opt.up)) > 0.5) throw InvalidInput("option --forward: parallel to --up");
  }
  opt.trust_up = args.has("trust-up");
  if (args.has("fallback")) opt.fallback = parse_template("fallback", *args.get("fallback"));
  opt.curve.target_vertices = args.integer("target-vertices", opt.curve.target_vertices, 100);
  if (args.has("template") && args.has("fallback"))
    throw InvalidInput("options --template and --fallback exclude each other");
  const bool show_progress = args.has("progress");
  ProgressCallback progress;
  if (show_progress) progress = [](double f, std::string_view stage) { return print_progress(f, std::string(stage)); };

  const auto t0 = std::chrono::steady_clock::now();
  const Mesh mesh = read_mesh(mesh_path);
  const double read_ms = ms_since(t0);

  auto t = std::chrono::steady_clock::now();
  AutoSkeletonResult res;
  if (args.has("template")) {
    const SkeletonTemplate tmpl = parse_template("template", *args.get("template"));
    TemplateFitOptions fo;
    fo.up = opt.up;
    fo.forward = opt.forward.norm() > 0 ? opt.forward : opt.up.unitOrthogonal();
    res.skeleton = fit_skeleton_template(mesh, tmpl, fo);
    res.up = opt.up;
    res.forward = fo.forward;
    res.message = std::string("fitted the ") + skeleton_template_name(tmpl) + " template (up " + axis_name(fo.up) +
                  ", forward " + axis_name(fo.forward) + ")";
  } else {
    try {
      res = auto_skeleton(mesh, opt, progress);
    } catch (const NoBodyPlan& e) {
      if (show_progress) std::fputc('\n', stderr);
      throw InvalidInput(mesh_path + ": " + e.what() + " (--fallback quadruped|biped|bird|chain, or --template)");
    }
  }
  const double skeleton_ms = ms_since(t);
  if (show_progress) std::fputc('\n', stderr);

  t = std::chrono::steady_clock::now();
  write_skeleton(*out, res.skeleton);
  const double write_ms = ms_since(t);
  const double total_ms = ms_since(t0);

  if (args.has("stats")) {
    const AutoSkeletonStats& s = res.stats;
    nlohmann::ordered_json j;
    j["mesh"] = mesh_path;
    j["skeleton"] = *out;
    j["vertices"] = mesh.vertex_count();
    j["faces"] = mesh.face_count();
    j["joints"] = res.skeleton.joint_count();
    j["body_plan"] = args.has("template") ? "template" : body_plan_name(res.kind);
    j["legs"] = res.legs;
    j["leg_alignment"] = res.leg_alignment;
    j["up"] = axis_name(res.up);
    j["forward"] = axis_name(res.forward);
    j["suggested_up"] = res.suggested_up ? axis_name(*res.suggested_up) : "";
    j["symmetry_confidence"] = res.symmetry.confidence;
    j["message"] = res.message;
    j["simplified_vertices"] = s.curve.simplified_vertices;
    j["holes_filled"] = s.curve.holes_filled;
    j["reoriented"] = s.curve.reoriented;
    j["components_dropped"] = s.curve.components_dropped;
    j["flow_iterations"] = s.curve.iterations;
    j["tree_nodes"] = s.tree_nodes;
    j["terminal_branches"] = s.terminal_branches;
    j["read_ms"] = read_ms;
    j["repair_ms"] = s.curve.repair_ms;
    j["close_ms"] = s.curve.close_ms;
    j["simplify_ms"] = s.curve.simplify_ms;
    j["flow_ms"] = s.curve.flow_ms;
    j["convert_ms"] = s.curve.convert_ms;
    j["symmetry_ms"] = s.symmetry_ms;
    j["analysis_ms"] = s.analysis_ms;
    j["joints_ms"] = s.joints_ms;
    j["skeleton_ms"] = skeleton_ms;
    j["write_ms"] = write_ms;
    j["total_ms"] = total_ms;
    std::cout << j.dump() << "\n";
  } else {
    std::printf("skeleton  %s: %d joints\n", mesh_path.c_str(), res.skeleton.joint_count());
    std::printf("found     %s\n", res.message.c_str());
    if (res.suggested_up)
      std::printf("up        suggested %s (legs point down along it)\n", axis_name(*res.suggested_up).c_str());
    std::printf("wrote     %s (%.0f ms)\n", out->c_str(), total_ms);
  }
  return 0;
}

ZOO_COMMAND("skeleton", "the automatic skeleton of a bare mesh (or a fitted template), written as a skeleton file",
            "usage: " + std::string(kUsage) +
                "\n\n"
                "Computes a skeleton for MESH in the original's text format (`index name x y z parentName`),\n"
                "named as examples/zoo/skeletons.md describes (.L is the animal's own left). The automatic\n"
                "skeleton takes the mesh's curve skeleton (mean curvature flow on a closed, simplified copy),\n"
                "finds the body plan (spine, head end, tail, four legs paired by the mesh's symmetry plane,\n"
                "ears/horns/trunk) and places the joints inside the mesh, centred in each limb's cross-section.\n"
                "Where no quadruped body plan is found it says so and fits a template (see --fallback).\n"
                "\noptions:\n"
                "  -o SKELETON.txt        the skeleton to write (required; replaced atomically)\n"
                "  --up AXIS              the mesh's up axis: x, y, z, -x, -y, -z (default y). When the legs\n"
                "                         clearly point along another axis, that one is used and reported\n"
                "  --trust-up             always use --up as given\n"
                "  --forward AXIS         where the head is (default: found from the shape)\n"
                "  --fallback NAME        the template when no body plan is found: quadruped,\n"
                "                         quadruped-no-tail, biped, bird, chain (default: biped for a mesh\n"
                "                         taller than long with limbs, quadruped for one with four, else an error)\n"
                "  --template NAME        skip the automatic skeleton: fit that template (up and --forward)\n"
                "  --target-vertices N    vertices of the simplified mesh the flow runs on (default 2500)\n"
                "  --progress             progress bar on stderr\n"
                "  --stats                print one JSON line: what was found and the time of each stage\n"
                "                         (read_ms, repair_ms, close_ms, simplify_ms, flow_ms, convert_ms,\n"
                "                         symmetry_ms, analysis_ms, joints_ms, write_ms, total_ms)\n"
                "\nExit status: 0 on success, 1 on bad input or when no body plan is found and no template\n"
                "applies (the message says why).\n",
            run_skeleton);

}  // namespace
}  // namespace zoo::cli
