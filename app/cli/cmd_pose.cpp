// zooworld-cli pose PROJECT --target "JOINT=x,y,z" ... [--rotate "JOINT=ax,ay,az,deg" ...] [--fix JOINT ...]
// -o OUT: poses a rigged project by moving and rotating joints (ARAP on the pseudo mesh, bone fit, skinning)
// and writes the posed surface.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <numbers>
#include <string>

#include "command.h"
#include "zoo/animation.h"
#include "zoo/error.h"
#include "zoo/export_range.h"
#include "zoo/frame_limits.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/util.h"

namespace zoo::cli {
namespace {

const char* kUsage =
    "zooworld-cli pose PROJECT --target \"JOINT=x,y,z\" ... [--offset \"JOINT=dx,dy,dz\" ...] "
    "[--rotate \"JOINT=ax,ay,az,degrees\" ...] [--fix JOINT ...] [--iterations N] [--refine N] -o OUT.(obj|off|ply) "
    "[--stats]\n"
    "       zooworld-cli pose PROJECT --frame N [--refine N] -o OUT.(obj|off|ply) [--stats]";

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// Joint index by name; InvalidInput listing the closest names otherwise.
int find_joint(const Skeleton& sk, const std::string& name, const std::string& option, const std::string& project) {
  const int j = sk.find(name);
  if (j >= 0) return j;
  const std::string ln = ascii_lower(name);
  std::vector<std::pair<size_t, std::string>> scored;
  for (const Joint& jt : sk.joints()) {
    const std::string lj = ascii_lower(jt.name);
    size_t d = edit_distance(ln, lj);
    if (!ln.empty() && (lj.find(ln) != std::string::npos || ln.find(lj) != std::string::npos))
      d = std::min<size_t>(d, 1);
    scored.emplace_back(d, jt.name);
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const size_t limit = std::max<size_t>(2, name.size() / 3);
  std::string close;
  int shown = 0;
  for (const auto& [d, n] : scored) {
    if (d > limit || shown == 5) break;
    close += (shown++ ? ", '" : "'") + n + "'";
  }
  std::string msg = "option --" + option + ": " + project + " has no joint '" + name + "'";
  if (!close.empty()) {
    msg += "; did you mean " + close + "?";
  } else if (sk.joint_count() <= 40) {
    msg += "; its joints are ";
    for (int k = 0; k < sk.joint_count(); ++k) msg += (k ? ", '" : "'") + sk.joint(k).name + "'";
  } else {
    msg += " (it has " + std::to_string(sk.joint_count()) + " joints)";
  }
  throw InvalidInput(msg);
}

/// "JOINT=a,b,c[,d]" -> (JOINT, `count` numbers). The name is everything before the last '='.
std::pair<std::string, std::vector<double>> parse_joint_numbers(const std::string& spec, const std::string& option,
                                                                size_t count, const std::string& form) {
  const auto eq = spec.rfind('=');
  if (eq == std::string::npos || eq == 0)
    throw InvalidInput("option --" + option + ": expected " + form + ", got '" + spec + "'");
  const std::string name = spec.substr(0, eq), rest = spec.substr(eq + 1);
  std::vector<std::string> toks(1);
  for (char c : rest) {
    if (c == ',')
      toks.emplace_back();
    else
      toks.back() += c;
  }
  if (toks.size() != count)
    throw InvalidInput("option --" + option + ": expected " + std::to_string(count) + " comma-separated numbers (" +
                       form + ") after '" + name + "=', got '" + rest + "' (in '" + spec + "')");
  std::vector<double> v(count);
  for (size_t c = 0; c < count; ++c) {
    std::string tok = toks[c];
    tok.erase(0, tok.find_first_not_of(" \t"));
    tok.erase(tok.find_last_not_of(" \t") + 1);
    try {
      size_t used = 0;
      v[c] = std::stod(tok, &used);
      if (used != tok.size() || !std::isfinite(v[c])) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw InvalidInput("option --" + option + ": '" + tok + "' is not a finite number (in '" + spec + "')");
    }
  }
  return {name, v};
}

/// "JOINT=x,y,z" -> (JOINT, xyz).
std::pair<std::string, Vec3> parse_joint_vector(const std::string& spec, const std::string& option) {
  const auto [name, v] = parse_joint_numbers(spec, option, 3, option == "offset" ? "JOINT=dx,dy,dz" : "JOINT=x,y,z");
  return {name, Vec3(v[0], v[1], v[2])};
}

/// "JOINT=ax,ay,az,degrees" -> (JOINT, rotation by `degrees` about the axis). InvalidInput on a zero axis.
std::pair<std::string, Eigen::Quaterniond> parse_joint_rotation(const std::string& spec) {
  const auto [name, v] = parse_joint_numbers(spec, "rotate", 4, "JOINT=ax,ay,az,degrees");
  const Vec3 axis(v[0], v[1], v[2]);
  const double n = axis.norm();
  if (!(n > 1e-12) || !std::isfinite(n))
    throw InvalidInput("option --rotate: the axis of '" + spec + "' is zero (or not finite); give a direction");
  const double radians = v[3] * std::numbers::pi / 180.0;
  return {name, Eigen::Quaterniond(Eigen::AngleAxisd(radians, axis / n))};
}

/// Refuses a pose that OUT cannot hold (issue 15; zoo/export_range.h): a posed joint or surface vertex that is not
/// finite or beyond ±1e15 m. Names `where` (the project and the frame or the pose), the joint (a handle before the
/// other joints: it is the cause; `handle_label` says which handle, "" for a joint that is none) or the vertex.
/// The joints are checked before the surface is skinned (or refined), the surface after.
void check_posed_joints(const Rig& rig, double metres_per_unit, const std::string& where, const std::string& out,
                        const std::function<std::string(int)>& handle_label) {
  const Points& J = rig.posed_joints();
  int bad = -1;
  std::string label;
  for (int j = 0; j < static_cast<int>(J.rows()); ++j) {
    if (first_row_beyond_export_range(J.row(j), metres_per_unit) < 0) continue;
    const std::string l = handle_label(j);
    if (bad < 0 || !l.empty()) bad = j, label = l;
    if (!l.empty()) break;
  }
  if (bad >= 0)
    throw InvalidInput(where + ": joint '" + rig.skeleton().joint(bad).name + "'" +
                       (label.empty() ? "" : " (" + label + ")") + " " + export_range_fault(J, bad, metres_per_unit) +
                       "; " + out + " not written");
}

void check_posed_surface(const Points& P, double metres_per_unit, const std::string& where, const std::string& out) {
  const Eigen::Index v = first_row_beyond_export_range(P, metres_per_unit);
  if (v >= 0)
    throw InvalidInput(where + ": posed vertex " + std::to_string(v) + " " + export_range_fault(P, v, metres_per_unit) +
                       "; " + out + " not written");
}

int run_pose(const std::vector<std::string>& argv) {
  Args args(argv, {"stats", "progress"});
  args.allow_only(
      {"target", "offset", "rotate", "fix", "iterations", "output", "frame", "stats", "progress", "refine"});
  args.expect_positionals(1, kUsage);
  const auto out = args.get("output");
  if (!out) throw InvalidInput("missing -o OUT.(obj|off|ply); usage: " + std::string(kUsage));
  const bool by_frame = args.has("frame");
  if (by_frame &&
      (args.has("target") || args.has("offset") || args.has("rotate") || args.has("fix") || args.has("iterations")))
    throw InvalidInput(
        "option --frame: poses the project's animation; it cannot be combined with --target, "
        "--offset, --rotate, --fix or --iterations");
  const int frame = by_frame ? args.integer("frame", 0, -static_cast<int>(kMaxFrameNumber)) : 0;
  if (by_frame) check_frame_number(frame, "option --frame");
  const int iterations = args.integer("iterations", 100, 0);
  // --refine N overrides the project's refinement setting (its "refine"; --refine 0: none).
  const int refine_arg = args.has("refine") ? args.integer("refine", 0, 0) : -1;
  const std::string project_path = args.positional()[0];
  {
    const std::string ext = mesh_file_extension(*out);
    if (ext != "obj" && ext != "off" && ext != "ply")
      throw InvalidInput("-o " + *out + ": the posed mesh must be .obj, .off or .ply");
  }

  const auto t0 = std::chrono::steady_clock::now();
  ProjectLoadReport load_report;
  Project project = load_project(project_path, {}, &load_report);
  for (const std::string& w : load_report.warnings) std::fprintf(stderr, "zooworld-cli pose: warning: %s\n", w.c_str());
  {
    std::error_code ec;
    if (std::filesystem::exists(*out, ec) && std::filesystem::equivalent(*out, project.mesh_path, ec))
      throw InvalidInput("-o " + *out +
                         " is the project's own mesh; writing the posed surface there would change the "
                         "rest pose (and make the cached weights stale)");
  }

  // Handles: the joints named by --target / --offset / --fix, in that order. Without any, the project's own
  // handles and saved targets (its saved pose).
  const Skeleton& sk = project.skeleton;
  struct Handle {
    int joint;
    Vec3 target;
    std::string spec;
  };
  std::vector<Handle> hs;
  auto add = [&](int j, const Vec3& target, const std::string& spec) {
    for (const Handle& h : hs)
      if (h.joint == j)
        throw InvalidInput("joint '" + sk.joint(j).name + "' is given twice ('" + h.spec + "' and '" + spec + "')");
    hs.push_back({j, target, spec});
  };
  for (const std::string& spec : args.all("target")) {
    const auto [name, p] = parse_joint_vector(spec, "target");
    add(find_joint(sk, name, "target", project_path), p, "--target " + spec);
  }
  for (const std::string& spec : args.all("offset")) {
    const auto [name, d] = parse_joint_vector(spec, "offset");
    const int j = find_joint(sk, name, "offset", project_path);
    add(j, sk.joint(j).position + d, "--offset " + spec);
  }
  for (const std::string& name : args.all("fix")) {
    const int j = find_joint(sk, name, "fix", project_path);
    add(j, sk.joint(j).position, "--fix " + name);
  }
  // Rotations: the joints named by --rotate, each turning its subtree about itself (zoo/rig.h).
  std::vector<int> rot_joints;
  std::vector<Eigen::Quaterniond> rotations;
  for (const std::string& spec : args.all("rotate")) {
    const auto [name, q] = parse_joint_rotation(spec);
    const int j = find_joint(sk, name, "rotate", project_path);
    if (std::find(rot_joints.begin(), rot_joints.end(), j) != rot_joints.end())
      throw InvalidInput("option --rotate: joint '" + sk.joint(j).name + "' is rotated twice");
    if (sk.children(j).empty())
      throw InvalidInput("option --rotate: joint '" + sk.joint(j).name + "' of " + project_path +
                         " is a leaf: it has no bone to rotate (rotate its parent joint)");
    rot_joints.push_back(j);
    rotations.push_back(q);
  }
  const bool own_handles = hs.empty() && rot_joints.empty();
  if (!own_handles) {  // no need to restore the saved pose
    project.handles.clear();
    project.rotations.clear();
  }

  ProgressCallback progress;
  if (args.has("progress"))
    progress = [](double f, std::string_view stage) { return print_progress(f, std::string(stage)); };
  RigFromProjectReport rr;
  RigFromProjectOptions ro;
  ro.restore_iterations = iterations;
  Rig rig = rig_from_project(project, progress, ro, &rr);
  if (rr.weights_recomputed)
    std::fprintf(stderr,
                 "zooworld-cli pose: note: %s; bone-heat weights recomputed (%.0f ms; `zooworld-cli rig` "
                 "again to cache them)\n",
                 rr.stale_reason.c_str(), rr.weights_ms);
  const double load_ms = ms_since(t0) - rr.pose_ms;

  PoseStats ps;
  long long solves = 0;  // --frame: frames posed by an ARAP solve to reach it (held poses are not solved)
  if (by_frame) {        // the frame exactly as every export bakes it (zoo/animation.h)
    const std::optional<AnimationClip>& clip = project.animation;
    if (!clip) throw InvalidInput("option --frame: " + project_path + " has no animation");
    const auto tb = std::chrono::steady_clock::now();
    try {
      solves = bake(rig, *clip, frame, frame).solves;
    } catch (const InvalidInput& e) {  // a track of an unknown joint, a frame beyond the bounds: name the project
      throw InvalidInput(project_path + ": " + e.what());
    }
    ps.arap_ms = ms_since(tb);
  } else if (!own_handles) {
    std::vector<int> hv;
    Points targets(static_cast<Eigen::Index>(hs.size()), 3);
    for (size_t k = 0; k < hs.size(); ++k) {
      hv.push_back(rig.pseudo_mesh().joint_vertex[hs[k].joint]);
      targets.row(static_cast<Eigen::Index>(k)) = hs[k].target.transpose();
    }
    rig.set_handles(hv);
    rig.set_rotation_handles(rot_joints);
    ps = rig.pose(targets, rotations, iterations);
  } else if (rr.pose_ms > 0) {
    ps.arap_ms = rr.pose_ms;  // the saved pose, restored by rig_from_project
    ps.iterations = iterations;
  }

  // Where the pose comes from (for the message if the file cannot hold it), and which joints are its handles.
  std::string where = project_path + ": the pose";
  if (by_frame)
    where = project_path + ": frame " + std::to_string(frame);
  else if (own_handles)
    where = project_path + ": the saved pose";
  const std::vector<int>& jv = rig.pseudo_mesh().joint_vertex;
  check_posed_joints(rig, project.metres_per_unit, where, *out, [&](int j) -> std::string {
    for (const Handle& h : hs)
      if (h.joint == j) return h.spec;
    const std::vector<int>& hv = rig.handles();
    if (std::find(hv.begin(), hv.end(), jv[static_cast<size_t>(j)]) == hv.end()) return "";
    return by_frame ? "a keyed handle" : "a handle";
  });
  auto t = std::chrono::steady_clock::now();
  const int refine = refine_arg >= 0 ? refine_arg : rig.options().refine_iterations;
  rig.set_refine_iterations(refine);
  const Points& P = rig.posed_surface();
  const double refine_ms = refine > 0 ? ms_since(t) : 0.0;
  t = std::chrono::steady_clock::now();
  check_posed_surface(P, project.metres_per_unit, where, *out);
  write_mesh(*out, Mesh{P, rig.surface().F});
  const double write_ms = ms_since(t);

  if (args.has("stats")) {
    nlohmann::ordered_json j;
    j["project"] = project_path;
    j["output"] = *out;
    j["vertices"] = rig.surface().vertex_count();
    j["bones"] = sk.bone_count();
    j["handles"] = rig.handles().size();
    j["rotation_handles"] = rig.rotation_handles().size();
    j["weights_recomputed"] = rr.weights_recomputed;
    j["load_ms"] = load_ms;
    j["arap_ms"] = ps.arap_ms;
    j["fit_ms"] = ps.fit_ms;
    j["skin_ms"] = ps.skin_ms;
    j["refine_ms"] = refine_ms;  // skinning again + the refinement's precompute and iterations
    j["refine_iterations"] = refine;
    j["write_ms"] = write_ms;
    j["iterations"] = ps.iterations;
    j["energy"] = ps.energy;
    if (by_frame) j["frame_solves"] = solves;
    std::cout << j.dump() << "\n";
  }
  return 0;
}

ZOO_COMMAND("pose", "pose a rigged .zoo project by moving joints; write the posed surface",
            "usage: " + std::string(kUsage) +
                "\n\n"
                "Loads PROJECT (from `zooworld-cli rig`), makes the named joints handles of the pseudo mesh, moves\n"
                "them to their targets and lets every other joint follow as rigidly as possible (ARAP on the\n"
                "pseudo mesh from the rest pose), fits one rigid transform per bone and skins the surface. Writes\n"
                "the posed surface in the input mesh's vertex order.\n"
                "With no --target / --offset / --fix, the project's own handles and saved targets are used (its\n"
                "saved pose; the rest pose if it has none).\n"
                "\noptions:\n"
                "  --target \"JOINT=x,y,z\"     move JOINT (named as in the skeleton) to x,y,z (repeatable)\n"
                "  --offset \"JOINT=dx,dy,dz\"  move JOINT by dx,dy,dz from its rest position (repeatable)\n"
                "  --rotate \"JOINT=ax,ay,az,deg\"  turn JOINT's subtree by deg degrees about the axis (mesh\n"
                "                             coordinates) through the joint (repeatable; the joint stays where\n"
                "                             --target puts it, else at rest; not on a leaf joint)\n"
                "  --fix JOINT                keep JOINT at its rest position (repeatable)\n"
                "  --iterations N             ARAP iterations (default 100: converged from rest)\n"
                "  --frame N                  pose frame N of the project's animation, baked as `export` bakes it\n"
                "  --refine N                 refine the skinned surface by N whole-surface ARAP iterations\n"
                "                             (vertices one bone dominates held; docs/arap.md; default: the\n"
                "                             project's \"refine\" setting, off when it has none)\n"
                "  -o OUT                     posed surface (.obj, .off or .ply)\n"
                "  --progress                 progress bar on stderr if the weights must be recomputed\n"
                "  --stats                    print one JSON line: load_ms, arap_ms, fit_ms, skin_ms, write_ms,\n"
                "                             iterations, energy, ... (with --frame: frame_solves, the frames\n"
                "                             solved to reach it; held poses are not solved again)\n"
                "\nExample: zooworld-cli pose bear.zoo --offset \"foot.L=0,0.1,0\" --fix foot.R --fix hand.L \\\n"
                "           --fix hand.R -o bear_posed.obj\n"
                "\nExit status: 0 on success, 1 on bad input (unknown joint: the closest names are listed).\n",
            run_pose);

}  // namespace
}  // namespace zoo::cli
