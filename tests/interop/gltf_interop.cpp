// ctest driver (label "interop") for the glTF export, two checks on the scenes every exporter is checked with
// (interop_scenes.h) plus glTF-specific variants:
//   gltf_interop validate NODE VALIDATE_SCRIPT OUT_DIR   every variant (.glb and .gltf + .bin; 4 and 8 influences;
//                                                        Z-up and Y-up; one and several roots; uint16 joints and
//                                                        32-bit indices; scale channels, times from zero) through
//                                                        the Khronos glTF-Validator: 0 errors, warnings and infos
//   gltf_interop blender BLENDER CHECK_SCRIPT OUT_DIR    Blender 3.4 headless imports each .glb (and one .gltf)
//                                                        and compares the evaluated mesh with skin_frame_lbs
// Exit code: 0 all passed, 1 a check failed, 2 usage, 77 the tool (node + gltf-validator, or Blender) is not
// installed (ctest reports the test skipped).
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "interop_scenes.h"
#include "zoo/gltf_export.h"

namespace fs = std::filesystem;
using zoo::test::quoted;

namespace {

struct Variant {
  std::string file;  // name in OUT_DIR, .glb or .gltf
  zoo::ExportScene scene;
  zoo::GltfOptions options;
};

std::vector<Variant> validator_variants(int& failures) {
  std::vector<Variant> out;
  for (const zoo::test::InteropCase& c : zoo::test::interop_cases()) {
    zoo::ExportScene s;
    try {
      s = zoo::test::make_interop_scene(c);
    } catch (const std::exception& e) {
      std::cout << "=== " << c.name << ": " << e.what() << ": FAILED" << std::endl;
      ++failures;
      continue;
    }
    out.push_back({c.name + ".glb", s, {}});
    out.push_back({c.name + ".gltf", s, {}});
  }
  {
    zoo::test::TubeSceneOptions o;
    o.frames = 12;
    o.first_frame = -5;
    zoo::GltfOptions g;
    g.scale_channels = true;
    g.times_from_zero = true;
    g.pretty_json = false;
    g.animation_name = "walk";
    out.push_back({"tube_scale_from_zero.glb", zoo::test::make_tube_scene(o), g});
    out.push_back({"tube_scale_from_zero.gltf", zoo::test::make_tube_scene(o), g});
  }
  {
    zoo::test::TubeSceneOptions o;  // > 65535 vertices, > 256 bones
    o.rings = 520;
    o.segments = 128;
    o.bones = 300;
    o.length = 30;
    o.frames = 4;
    o.bend_degrees = 2;
    out.push_back({"tube_300_bones_66k_vertices.glb", zoo::test::make_tube_scene(o), {}});
  }
  return out;
}

int validate(const std::string& node, const std::string& script, const std::string& out_dir) {
  if (!fs::exists(node)) {
    std::cout << "node not found at '" << node << "': skipped\n";
    return 77;
  }
  const fs::path validator = fs::path(script).parent_path() / "../../tools/node_modules/gltf-validator/package.json";
  if (!fs::exists(validator)) {
    std::cout << "gltf-validator not installed (" << validator.string() << "; run scripts/setup.sh): skipped\n";
    return 77;
  }
  int failures = 0;
  std::string files;
  for (const Variant& v : validator_variants(failures)) {
    const std::string path = (fs::path(out_dir) / v.file).string();
    zoo::write_gltf(path, v.scene, v.options);
    std::cout << "=== wrote " << v.file << ": " << v.scene.V.rows() << " vertices, " << v.scene.bone_count()
              << " bones, " << v.scene.frame_count() << " frames, " << fs::file_size(path) << " bytes" << std::endl;
    files += " " + quoted(path);
  }
  const int rc = zoo::test::run_echoed(quoted(node) + " " + quoted(script) + " --no-infos" + files + " 2>&1");
  std::cout << "=== glTF-Validator: " << (rc == 0 ? "passed" : "FAILED (exit " + std::to_string(rc) + ")") << std::endl;
  return failures == 0 && rc == 0 ? 0 : 1;
}

int blender_check(const std::string& blender, const std::string& script, const std::string& out_dir) {
  if (!fs::exists(blender)) {
    std::cout << "Blender not found at '" << blender << "': skipped\n";
    return 77;
  }
  int failures = 0;
  for (const zoo::test::InteropCase& c : zoo::test::interop_cases()) {
    zoo::ExportScene s;
    try {
      s = zoo::test::make_interop_scene(c);
    } catch (const std::exception& e) {
      std::cout << "=== " << c.name << ": " << e.what() << ": FAILED" << std::endl;
      ++failures;
      continue;
    }
    const std::string json = (fs::path(out_dir) / (c.name + ".json")).string();
    zoo::test::write_expected_json(json, s);
    std::vector<std::string> files = {(fs::path(out_dir) / (c.name + ".glb")).string()};
    if (c.name == "tube_zup_cm_multiroot_unused") files.push_back((fs::path(out_dir) / (c.name + ".gltf")).string());
    for (const std::string& file : files) {
      zoo::write_gltf(file, s);
      std::cout << "=== " << fs::path(file).filename().string() << ": " << s.V.rows() << " vertices, " << s.bone_count()
                << " bones, " << s.frame_count() << " frames" << std::endl;
      const int rc = zoo::test::run_echoed(quoted(blender) + " -b --factory-startup --python " + quoted(script) +
                                           " -- " + quoted(file) + " " + quoted(json) + " 2>&1");
      std::cout << "=== " << fs::path(file).filename().string() << ": "
                << (rc == 0 ? "passed" : "FAILED (exit " + std::to_string(rc) + ")") << std::endl;
      failures += rc != 0;
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5 || (std::string(argv[1]) != "validate" && std::string(argv[1]) != "blender")) {
    std::cerr << "usage: gltf_interop validate NODE VALIDATE_SCRIPT OUT_DIR\n"
                 "       gltf_interop blender BLENDER CHECK_SCRIPT OUT_DIR\n";
    return 2;
  }
  const std::string mode = argv[1], tool = argv[2], script = argv[3], out_dir = argv[4];
  fs::create_directories(out_dir);
  try {
    return mode == "validate" ? validate(tool, script, out_dir) : blender_check(tool, script, out_dir);
  } catch (const std::exception& e) {
    std::cout << "=== error: " << e.what() << std::endl;
    return 1;
  }
}
