// ctest driver (label "interop"): a rig made in Blender 3.4 headless (blender_rig_export.py: a generated body, an
// armature with a disconnected bone, parented with automatic weights, a few keyed rotations) imports into
// ZooWorld from its glTF and its FBX export with its bones, its weights and its motion:
//   rig_import_interop BLENDER EXPORT_SCRIPT OUT_DIR
// Checked per file: every Blender bone is a joint at the bone's tail (leaf tails of the glTF, which does not store
// them, only in direction), parented through the bone's head; every vertex's weights are Blender's vertex groups
// (the largest 4, renormalised: what both exporters write) within 1e-5; the file's motion skinned at the last
// frame is Blender's evaluated mesh within 1e-4 of the diagonal, and so is the imported clip baked on the imported
// rig (a rigid bone motion: no ARAP solve). Blender's coordinates (Z up) are brought into
// the files' (Y up: (x, y, z) -> (x, z, -y); FBX in Blender's default centimetres) independently of the importer.
// Exit code: 0 passed, 1 a check failed, 77 Blender is not installed (ctest reports the test skipped).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "interop_scenes.h"
#include "zoo/animation_bake.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/rig.h"
#include "zoo/rig_import.h"

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  std::cout << (ok ? "  ok    " : "  FAIL  ") << what << std::endl;
  failures += ok ? 0 : 1;
}

Eigen::Vector3d vec(const nlohmann::json& a) { return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()}; }

void check_file(const std::string& file, const nlohmann::json& exp, double scale) {
  std::cout << "=== " << file << std::endl;
  zoo::RigImport in;
  try {
    in = zoo::import_rigged(file);
  } catch (const std::exception& e) {
    check(false, std::string("import: ") + e.what());
    return;
  }
  // Blender world (Z up, metres) -> the file's coordinates.
  auto to_file = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return Eigen::Vector3d(p.x(), p.z(), -p.y()) * scale;
  };
  const zoo::Points& V = in.surface.V;
  const double diag = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  const zoo::Skeleton& sk = in.skeleton;
  check(in.up == zoo::UpAxis::Y, "up axis Y");
  check(std::abs(in.metres_per_unit * scale - 1.0) < 1e-9, "unit: " + std::to_string(in.metres_per_unit) + " m");

  // Bones: joint at the tail, parent joint at the head.
  for (const auto& [name, b] : exp["bones"].items()) {
    const int j = sk.find(name);
    check(j >= 0, "bone " + name + " is a joint");
    if (j < 0) continue;
    const Eigen::Vector3d head = to_file(vec(b["head"])), tail = to_file(vec(b["tail"]));
    const zoo::Vec3 got_head = sk.joint(sk.joint(j).parent).position, got_tail = sk.joint(j).position;
    check((got_head - head).norm() <= 1e-5 * diag, "bone " + name + ": head at Blender's head");
    const bool leaf = sk.children(j).empty();
    if (leaf && in.report.guessed_tails > 0) {  // glTF: no tail in the file; along the bone's axis
      const double c = (got_tail - got_head).normalized().dot((tail - head).normalized());
      check(c > 1 - 1e-6, "bone " + name + ": guessed tail along Blender's bone (cos " + std::to_string(c) + ")");
    } else {
      check((got_tail - tail).norm() <= 1e-5 * diag, "bone " + name + ": tail at Blender's tail");
    }
    if (!b["parent"].is_null()) {  // the parent bone, possibly through a connector joint at a disconnected head
      int p = sk.joint(j).parent;
      if (exp["bones"].contains(sk.joint(p).name) == false && p != sk.root()) p = sk.joint(p).parent;
      check(sk.joint(p).name == b["parent"].get<std::string>(), "bone " + name + ": parent " + sk.joint(p).name);
    }
  }

  // Weights: nearest Blender vertex, its groups' largest 4 renormalised.
  const auto& bv = exp["vertices"];
  std::vector<Eigen::Vector3d> blender_rest, blender_posed;
  for (const auto& p : bv) blender_rest.push_back(to_file(vec(p)));
  for (const auto& p : exp["posed"]) blender_posed.push_back(to_file(vec(p)));
  double worst_w = 0, worst_place = 0, worst_pose = 0;
  const std::vector<Eigen::Isometry3d>& last = in.frames.back();
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    size_t best = 0;
    double best_d = 1e300;
    for (size_t i = 0; i < blender_rest.size(); ++i) {
      const double d = (blender_rest[i] - V.row(v).transpose()).norm();
      if (d < best_d) best_d = d, best = i;
    }
    worst_place = std::max(worst_place, best_d / diag);
    std::vector<std::pair<double, std::string>> groups;
    for (const auto& [bone, w] : exp["weights"][best].items()) groups.emplace_back(w.get<double>(), bone);
    std::sort(groups.rbegin(), groups.rend());
    groups.resize(std::min<size_t>(groups.size(), 4));
    double total = 0;
    for (const auto& g : groups) total += g.first;
    std::map<std::string, double> want, got;
    for (const auto& g : groups) want[g.second] = g.first / total;
    zoo::Vec3 skinned = zoo::Vec3::Zero();
    for (int k = 0; k < in.weights.influences; ++k) {
      const double w = in.weights.weight(v, k);
      if (w <= 0) continue;
      const int b = in.weights.bone(v, k);
      got[sk.joint(sk.bone(b).child_joint).name] += w;
      skinned += w * (last[static_cast<size_t>(b)] * zoo::Vec3(V.row(v).transpose()));
    }
    for (const auto& [bone, w] : want) worst_w = std::max(worst_w, std::abs(w - got[bone]));
    for (const auto& [bone, w] : got) worst_w = std::max(worst_w, std::abs(w - want[bone]));
    worst_pose = std::max(worst_pose, (skinned - blender_posed[best]).norm() / diag);
  }
  check(V.rows() == static_cast<Eigen::Index>(bv.size()), "vertices: " + std::to_string(V.rows()));
  check(worst_place <= 1e-6,
        "every vertex at a Blender vertex (worst " + std::to_string(worst_place) + " of the diagonal)");
  check(worst_w <= 1e-5, "weights are Blender's vertex groups (worst difference " + std::to_string(worst_w) + ")");
  const int frames = exp["frames"][1].get<int>() - exp["frames"][0].get<int>() + 1;
  check(in.clip && in.clip->frame_count() == frames && in.clip->fps == exp["fps"].get<double>(),
        "animation: " + std::to_string(in.clip ? in.clip->frame_count() : 0) + " frames at " +
            std::to_string(in.clip ? in.clip->fps : 0) + " fps");
  check(worst_pose <= 1e-4, "the last frame, skinned, is Blender's evaluated mesh (worst " +
                                std::to_string(worst_pose) + " of the diagonal)");
  // The imported clip poses the rig as Blender does: its keys are a rigid bone motion, baked without ARAP.
  if (!in.clip) return;
  try {
    zoo::Rig rig = zoo::Rig::assemble(in.surface, in.skeleton, zoo::build_pseudo_mesh(in.skeleton), in.weights);
    const zoo::BakedClip baked = zoo::bake(rig, *in.clip, in.clip->last_frame, in.clip->last_frame);
    check(baked.solves == 0, "the imported clip is played as keyed (" + std::to_string(baked.solves) + " ARAP solves)");
    const zoo::Points& P = rig.posed_surface();
    double worst = 0;
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      size_t best = 0;
      double best_d = 1e300;
      for (size_t i = 0; i < blender_rest.size(); ++i) {
        const double d = (blender_rest[i] - V.row(v).transpose()).norm();
        if (d < best_d) best_d = d, best = i;
      }
      worst = std::max(worst, (P.row(v).transpose() - blender_posed[best]).norm() / diag);
    }
    check(worst <= 1e-4, "the imported project's last frame (bake) is Blender's evaluated mesh (worst " +
                             std::to_string(worst) + " of the diagonal)");
  } catch (const std::exception& e) {
    check(false, std::string("bake of the imported clip: ") + e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: rig_import_interop BLENDER EXPORT_SCRIPT OUT_DIR\n";
    return 2;
  }
  const std::string blender = argv[1], script = argv[2], out_dir = argv[3];
  if (!std::filesystem::exists(blender)) {
    std::cout << "Blender not found at " << blender << ": skipped\n";
    return 77;
  }
  std::filesystem::create_directories(out_dir);
  using zoo::test::quoted;
  const int rc = zoo::test::run_echoed(quoted(blender) + " -b --factory-startup --python " + quoted(script) + " -- " +
                                       quoted(out_dir) + " 2>&1");
  if (rc != 0) {
    std::cout << "Blender failed (exit " << rc << ")\n";
    return 1;
  }
  std::ifstream f(std::filesystem::path(out_dir) / "rig.json");
  const nlohmann::json exp = nlohmann::json::parse(f);
  check_file((std::filesystem::path(out_dir) / "rig.glb").string(), exp, 1.0);
  check_file((std::filesystem::path(out_dir) / "rig.fbx").string(), exp, 100.0);  // Blender's FBX: centimetres
  std::cout << (failures == 0 ? "passed" : "FAILED") << std::endl;
  return failures == 0 ? 0 : 1;
}
