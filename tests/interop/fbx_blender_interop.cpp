// ctest driver (label "interop"): writes synthetic skinned animations with zoo::write_fbx, the expected
// skinned vertices (skin_frame_lbs) at several frames as JSON, and runs Blender 3.4 headless on each:
//   fbx_blender_interop BLENDER CHECK_SCRIPT OUT_DIR
// The scenes are the ones every exporter is checked with (interop_scenes.h).
// Exit code: 0 all passed, 1 a check failed, 77 Blender is not installed (ctest reports the test skipped).
#include <filesystem>
#include <iostream>
#include <string>

#include "interop_scenes.h"
#include "zoo/fbx_export.h"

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
  using zoo::test::quoted;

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
    const std::string fbx = (std::filesystem::path(out_dir) / (c.name + ".fbx")).string();
    const std::string json = (std::filesystem::path(out_dir) / (c.name + ".json")).string();
    zoo::write_fbx(fbx, s);
    zoo::test::write_expected_json(json, s);
    std::cout << "=== " << c.name << ": " << s.V.rows() << " vertices, " << s.bone_count() << " bones, "
              << s.frame_count() << " frames" << std::endl;
    const int rc = zoo::test::run_echoed(quoted(blender) + " -b --factory-startup --python " + quoted(script) + " -- " +
                                         quoted(fbx) + " " + quoted(json) + " 2>&1");
    std::cout << "=== " << c.name << ": " << (rc == 0 ? "passed" : "FAILED (exit " + std::to_string(rc) + ")")
              << std::endl;
    failures += rc != 0;
  }
  return failures == 0 ? 0 : 1;
}
