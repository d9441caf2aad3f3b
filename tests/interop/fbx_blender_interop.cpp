// ctest driver (label "interop"): writes synthetic skinned animations with zoo::write_fbx, the expected
// skinned vertices (skin_frame_lbs) at several frames as JSON, and runs Blender 3.4 headless on each:
//   fbx_blender_interop BLENDER CHECK_SCRIPT OUT_DIR
// Exit code: 0 all passed, 1 a check failed, 77 Blender is not installed (ctest reports the test skipped).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <sys/wait.h>

#include "fbx_test_scenes.h"
#include "zoo/export_scene.h"
#include "zoo/fbx_export.h"
#include "zoo/mesh_io.h"

namespace {

void write_expected(const std::string& path, const zoo::ExportScene& s) {
  std::ofstream out(path);
  out.precision(17);
  out << "{\"up\": \"" << (s.up == zoo::UpAxis::Y ? "Y" : "Z") << "\", \"metres_per_unit\": " << s.metres_per_unit
      << ", \"fps\": " << s.fps << ", \"first_frame\": " << s.first_frame << ", \"frame_count\": " << s.frame_count()
      << ", \"vertex_count\": " << s.V.rows() << ",\n \"bones\": [";
  for (int b = 0; b < s.bone_count(); ++b) out << (b ? ", " : "") << '"' << s.bones[b].name << '"';
  out << "],\n \"frames\": [";
  const int n = s.frame_count();
  const int picks[] = {0, n / 4, n / 2, (3 * n) / 4, n - 1};
  int last = -1;
  bool first = true;
  for (int k : picks) {
    if (k == last) continue;
    last = k;
    const zoo::Points P = zoo::skin_frame_lbs(s, k);
    out << (first ? "" : ",") << "\n  {\"index\": " << k << ", \"vertices\": [";
    first = false;
    for (Eigen::Index v = 0; v < P.rows(); ++v)
      out << (v ? "," : "") << '[' << P(v, 0) << ',' << P(v, 1) << ',' << P(v, 2) << ']';
    out << "]}";
  }
  out << "\n]}\n";
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: fbx_blender_interop BLENDER CHECK_SCRIPT OUT_DIR\n";
    return 2;
  }
  const std::string blender = argv[1], script = argv[2], out_dir = argv[3];
  if (!std::filesystem::exists(blender)) {
    std::cout << "Blender not found at " << blender << ": skipped\n";
    return 77;
  }
  std::filesystem::create_directories(out_dir);

  struct Case {
    std::string name;
    zoo::test::TubeSceneOptions o;
  };
  std::vector<Case> cases;
  {
    Case c{"tube_yup_metres", {}};
    c.o.frames = 30;
    c.o.fps = 24;
    cases.push_back(c);
  }
  {
    Case c{"tube_zup_cm_multiroot_unused", {}};
    c.o.up = zoo::UpAxis::Z;
    c.o.metres_per_unit = 0.01;
    c.o.length = 300;
    c.o.radius = 20;
    c.o.bones = 5;
    c.o.multi_root = true;
    c.o.unused_bone = true;
    c.o.rotated_rest = true;
    c.o.spin = true;
    c.o.frames = 24;
    c.o.fps = 30;
    c.o.first_frame = 10;
    cases.push_back(c);
  }
  {
    Case c{"tube_dense_8_bones", {}};
    c.o.rings = 60;
    c.o.segments = 32;
    c.o.bones = 8;
    c.o.frames = 40;
    c.o.bend_degrees = 35;
    c.o.rotated_rest = true;
    cases.push_back(c);
  }

  // Zoo animals (examples/fetch_zoo.sh) with the same rig along their longest side: real meshes through
  // Blender's mesh validation; the bear is the original prototype's Z-up mesh, the armadillo goes in as Y-up mm.
  {
    Case c{"zoo_bear", {}};
    c.o.up = zoo::UpAxis::Z;
    c.o.bones = 6;
    c.o.frames = 30;
    c.o.bend_degrees = 25;
    cases.push_back(c);
  }
  {
    Case c{"zoo_armadillo", {}};
    c.o.up = zoo::UpAxis::Y;
    c.o.metres_per_unit = 0.001;
    c.o.bones = 7;
    c.o.frames = 24;
    c.o.bend_degrees = 20;
    c.o.multi_root = true;
    cases.push_back(c);
  }

  int failures = 0;
  for (const Case& c : cases) {
    zoo::ExportScene s;
    if (c.name.rfind("zoo_", 0) == 0) {
      const std::string animal = c.name.substr(4);
      const std::string mesh = std::string(ZOO_ZOO_MESH_DIR) + "/" + animal + ".off";
      if (!std::filesystem::exists(mesh)) {
        std::cout << "=== " << c.name << ": " << mesh << " missing (run scripts/setup.sh): FAILED" << std::endl;
        ++failures;
        continue;
      }
      s = zoo::test::make_mesh_rig_scene(zoo::read_mesh(mesh), animal, c.o);
    } else {
      s = zoo::test::make_tube_scene(c.o);
    }
    const std::string fbx = (std::filesystem::path(out_dir) / (c.name + ".fbx")).string();
    const std::string json = (std::filesystem::path(out_dir) / (c.name + ".json")).string();
    zoo::write_fbx(fbx, s);
    write_expected(json, s);
    const std::string cmd = "\"" + blender + "\" -b --factory-startup --python \"" + script + "\" -- \"" + fbx +
                            "\" \"" + json + "\" 2>&1";
    std::cout << "=== " << c.name << ": " << s.V.rows() << " vertices, " << s.bone_count() << " bones, "
              << s.frame_count() << " frames\n$ " << cmd << std::endl;
    const int status = std::system(cmd.c_str());
    const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::cout << "=== " << c.name << ": " << (rc == 0 ? "passed" : "FAILED (exit " + std::to_string(rc) + ")")
              << std::endl;
    failures += rc != 0;
  }
  return failures == 0 ? 0 : 1;
}
