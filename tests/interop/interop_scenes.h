#pragma once
// What the exporters' interop drivers (fbx_blender_interop.cpp, gltf_interop.cpp) share: the scenes every
// exporter is checked with, the expected-data JSON the Blender checks read (blender_check_common.py), and
// running a check command.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "support/export_test_scenes.h"
#include "zoo/project.h"
#include "support/zoo_meshes.h"
#include "zoo/export_scene.h"
#include "zoo/mesh_io.h"

namespace zoo::test {

struct InteropCase {
  std::string name;  ///< "zoo_ANIMAL" rigs examples/zoo/meshes/ANIMAL.off, anything else is a tube
  TubeSceneOptions o;
};

/// Y-up metres; Z-up centimetres with several roots, an unused bone and a spinning root; a dense tube with 8
/// bones; 8 real influences per vertex; the zoo bear (the original prototype's Z-up mesh) and the armadillo
/// (Y-up, millimetres, several roots).
inline std::vector<InteropCase> interop_cases() {
  std::vector<InteropCase> cases;
  {
    InteropCase c{"tube_yup_metres", {}};
    c.o.frames = 30;
    c.o.fps = 24;
    cases.push_back(c);
  }
  // Signed up axes (a mesh lying upside down, or on its side): -Y up, and X up.
  for (const auto& [name, up] :
       {std::pair<const char*, UpAxis>{"tube_negy_up", UpAxis::NegY}, {"tube_x_up", UpAxis::X}}) {
    InteropCase c{name, {}};
    c.o.up = up;
    c.o.frames = 12;
    c.o.bones = 3;
    cases.push_back(c);
  }
  {
    InteropCase c{"tube_zup_cm_multiroot_unused", {}};
    c.o.up = UpAxis::Z;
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
    InteropCase c{"tube_dense_8_bones", {}};
    c.o.rings = 60;
    c.o.segments = 32;
    c.o.bones = 8;
    c.o.frames = 40;
    c.o.bend_degrees = 35;
    c.o.rotated_rest = true;
    cases.push_back(c);
  }
  {
    InteropCase c{"tube_8_influences", {}};
    c.o.rings = 40;
    c.o.segments = 24;
    c.o.bones = 10;
    c.o.influences = 8;
    c.o.spread = 8;
    c.o.frames = 20;
    c.o.bend_degrees = 30;
    c.o.rotated_rest = true;
    cases.push_back(c);
  }
  {
    InteropCase c{"zoo_bear", {}};
    c.o.up = UpAxis::Z;
    c.o.bones = 6;
    c.o.frames = 30;
    c.o.bend_degrees = 25;
    cases.push_back(c);
  }
  {
    InteropCase c{"zoo_armadillo", {}};
    c.o.up = UpAxis::Y;
    c.o.metres_per_unit = 0.001;
    c.o.bones = 7;
    c.o.frames = 24;
    c.o.bend_degrees = 20;
    c.o.multi_root = true;
    cases.push_back(c);
  }
  return cases;
}

/// The scene of a case. Throws std::runtime_error if a zoo mesh is missing (examples/fetch_zoo.sh, setup).
inline ExportScene make_interop_scene(const InteropCase& c) {
  if (c.name.rfind("zoo_", 0) != 0) return make_tube_scene(c.o);
  const std::string animal = c.name.substr(4);
  const std::string mesh = test::zoo_mesh(animal);
  if (!std::filesystem::exists(mesh)) throw std::runtime_error(mesh + " missing (run scripts/setup.sh)");
  return make_mesh_rig_scene(read_mesh(mesh), animal, c.o);
}

/// The expected data the Blender checks compare with (format in blender_check_common.py): the scene's own
/// LBS surface (skin_frame_lbs, project coordinates) at clip indices 0, N/4, N/2, 3N/4 and N - 1.
inline void write_expected_json(const std::string& path, const ExportScene& s) {
  std::ofstream out(path);
  out.precision(17);
  out << "{\"up\": \"" << up_axis_name(s.up) << "\", \"metres_per_unit\": " << s.metres_per_unit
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
    const Points P = skin_frame_lbs(s, k);
    out << (first ? "" : ",") << "\n  {\"index\": " << k << ", \"vertices\": [";
    first = false;
    for (Eigen::Index v = 0; v < P.rows(); ++v)
      out << (v ? "," : "") << '[' << P(v, 0) << ',' << P(v, 1) << ',' << P(v, 2) << ']';
    out << "]}";
  }
  out << "\n]}\n";
  if (!out) throw std::runtime_error("cannot write " + path);
}

/// Runs a shell command (its output goes to ours), echoing it first; returns its exit code (-1 if it died).
inline int run_echoed(const std::string& cmd) {
  std::cout << "$ " << cmd << std::endl;
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string quoted(const std::string& s) { return "\"" + s + "\""; }

}  // namespace zoo::test
