// zooworld-cli gait PROJECT.zoo --gait G --cycles N [...] -o OUT.zoo: generates a quadruped gait cycle as ordinary
// animation keys (zoo/gait.h) into a copy of the project.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <string>

#include "command.h"
#include "zoo/animation.h"
#include "zoo/error.h"
#include "zoo/gait.h"
#include "zoo/project.h"

namespace zoo::cli {
namespace {

const char* kUsage =
    "zooworld-cli gait PROJECT.zoo [--gait walk|amble|trot|pace|canter|gallop|bound] [--cycles N] [--stride L] "
    "[--speed V] [--fps F] [--in-place] -o OUT.zoo [--stats]";

std::string vec(const Vec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
  return b;
}

int run_gait(const std::vector<std::string>& argv) {
  Args args(argv, {"in-place", "stats"});
  args.allow_only({"gait", "cycles", "stride", "speed", "fps", "in-place", "output", "stats"});
  args.expect_positionals(1, kUsage);
  const auto out = args.get("output");
  if (!out) throw InvalidInput("missing -o OUT.zoo; usage: " + std::string(kUsage));
  const std::string in = args.positional()[0];
  // The save replaces OUT and removes OUT's other sidecars: none of them may be the input or one of its sidecars.
  std::vector<std::string> written = weights_sidecar_files(*out), inputs = weights_sidecar_files(in);
  written.push_back(*out);
  inputs.push_back(in);
  for (const std::string& w : written)
    for (const std::string& input : inputs)
      if (same_file(input, w))
        throw InvalidInput("-o " + *out + " would overwrite the input " + input + " (write the gait to a copy)");

  GaitOptions o;
  o.gait = parse_gait(args.get_or("gait", "walk"));
  o.cycles = args.integer("cycles", 1, 1);
  if (o.cycles > 1000) throw InvalidInput("option --cycles: at most 1000");
  if (args.has("stride")) {
    o.stride = args.number("stride", 0);
    if (!(o.stride > 0)) throw InvalidInput("option --stride: expected a positive length (mesh units)");
  }
  if (args.has("speed")) {
    o.speed = args.number("speed", 0);
    if (!(o.speed > 0)) throw InvalidInput("option --speed: expected a positive speed (mesh units per second)");
  }
  ProjectLoadReport load_report;
  Project project = load_project(in, {}, &load_report);
  for (const std::string& w : load_report.warnings) std::fprintf(stderr, "zooworld-cli gait: warning: %s\n", w.c_str());
  o.fps = 24;
  if (project.animation) o.fps = project.animation->fps;
  if (args.has("fps")) {
    o.fps = args.number("fps", 0);
    if (!(o.fps > 0) || o.fps > 1000) throw InvalidInput("option --fps: expected a number in (0, 1000]");
  }
  o.in_place = args.has("in-place");

  const GaitReport r = apply_gait(project, o);
  save_project(*out, project);

  const BodyPlan& p = r.plan;
  const Skeleton& s = project.skeleton;
  if (args.has("stats")) {
    nlohmann::ordered_json j;
    j["gait"] = gait_pattern(o.gait).name;
    j["cycles"] = o.cycles;
    j["cycle_frames"] = r.cycle_frames;
    j["fps"] = o.fps;
    j["stride"] = r.stride;
    j["speed"] = r.speed;
    j["leg_reach"] = r.leg_reach;
    j["in_place"] = o.in_place;
    for (LegId id : {LegId::LeftHind, LegId::LeftFore, LegId::RightHind, LegId::RightFore}) {
      nlohmann::ordered_json names = nlohmann::ordered_json::array();
      for (int k : p.leg(id).joints) names.push_back(s.joint(k).name);
      j["legs"][leg_short_name(id)] = names;
    }
    j["forward"] = {p.forward.x(), p.forward.y(), p.forward.z()};
    j["keyed_joints"] = r.keyed_joints;
    j["notes"] = r.notes;
    std::cout << j.dump() << "\n";
    return 0;
  }
  for (const std::string& n : r.notes) std::printf("note      %s\n", n.c_str());
  std::printf("body      forward %s, left %s, legs from the %s\n", vec(p.forward).c_str(), vec(p.left).c_str(),
              p.legs_from_names ? "joint names" : "geometry");
  for (LegId id : {LegId::LeftHind, LegId::LeftFore, LegId::RightHind, LegId::RightFore}) {
    const Leg& leg = p.leg(id);
    std::printf("  %s      %s ... %s (%zu joints)\n", leg_short_name(id), s.joint(leg.girdle_joint()).name.c_str(),
                s.joint(leg.foot()).name.c_str(), leg.joints.size());
  }
  std::printf("gait      %s, %d cycle(s) of %d frames at %g fps, stride %.4g, speed %.4g units/s%s\n",
              gait_pattern(o.gait).name, o.cycles, r.cycle_frames, o.fps, r.stride, r.speed,
              o.in_place ? ", in place" : ", root motion");
  std::string keyed;
  for (const std::string& k : r.keyed_joints) keyed += (keyed.empty() ? "" : " ") + k;
  std::printf("keys      %zu tracks: %s\n", r.keyed_joints.size(), keyed.c_str());
  std::printf("wrote     %s\n", out->c_str());
  return 0;
}

ZOO_COMMAND("gait", "generate a quadruped gait (walk, trot, gallop, ...) as animation keys",
            "usage: " + std::string(kUsage) +
                "\n\n"
                "Finds the four legs (front/hind, left/right from the joint names of examples/zoo/skeletons.md,\n"
                "checked against the geometry: left = up x forward; other names: the lowest symmetric chains,\n"
                "front towards the head), generates the gait from Hildebrand's duty factor and footfall phases\n"
                "(docs/gaits.md) and writes a copy of PROJECT with the keys as its animation (ordinary keys of\n"
                "the feet, the pelvis and chest, the head and the tail tip, editable like any key; the project's\n"
                "control points become exactly the keyed joints). The clip loops seamlessly.\n"
                "\noptions:\n"
                "  --gait G        walk (default), amble, trot, pace, canter, gallop, bound\n"
                "  --cycles N      strides in the clip (default 1)\n"
                "  --stride L      stride length in mesh units (default: from the leg length: each stance foot\n"
                "                  sweeps +-20 degrees about the vertical)\n"
                "  --speed V       body speed in mesh units per second (default: the gait's Froude number,\n"
                "                  v = sqrt(Fr g h) with h the leg length in metres: the project's metres per unit)\n"
                "  --fps F         frames per second (default: the project's clip, else 24)\n"
                "  --in-place      the body stays at the origin and stance feet slide back (for game engines);\n"
                "                  default: root motion, the body travels and planted feet stay fixed\n"
                "  -o OUT.zoo      the project to write (with its weights sidecar); must not be PROJECT\n"
                "  --stats         print one JSON line (legs, stride, frames, keyed joints, notes)\n"
                "\nExit status: 0 on success, 1 on bad input (the message names the fault, e.g. fewer than four\n"
                "legs found).\n",
            run_gait);

}  // namespace
}  // namespace zoo::cli
