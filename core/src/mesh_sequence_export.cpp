#include "zoo/mesh_sequence_export.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <system_error>

#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/util.h"

namespace zoo {

namespace {

namespace fs = std::filesystem;

bool supported(const std::string& ext) { return ext == "obj" || ext == "ply" || ext == "off"; }

std::string file_safe(const std::string& name) {
  std::string out = name.empty() ? std::string("mesh") : name;
  for (char& c : out) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '-' || c == '_' || c == '.')) c = '_';
  }
  return out;
}

std::string numbered(int number, int digits) {
  std::string d = std::to_string(std::abs(static_cast<long long>(number)));
  if (static_cast<int>(d.size()) < digits)
    d.insert(0, static_cast<std::size_t>(digits - static_cast<int>(d.size())), '0');
  return number < 0 ? "-" + d : d;
}

struct Target {
  fs::path dir;
  std::string stem;
  std::string ext;  // lower case, no dot
};

Target target_of(const std::string& pattern_or_dir, const std::string& scene_name, const MeshSequenceOptions& o) {
  if (pattern_or_dir.empty()) throw InvalidInput("mesh sequence: no target path given");
  const fs::path p(pattern_or_dir);
  const bool folder_syntax = pattern_or_dir.back() == '/';
  std::error_code ec;
  if (folder_syntax || fs::is_directory(p, ec)) {
    const std::string ext = o.extension;
    std::string e = ascii_lower(ext);
    if (!e.empty() && e[0] == '.') e.erase(0, 1);
    if (!supported(e)) throw InvalidInput("mesh sequence: format '" + ext + "' is not one of obj, ply, off");
    return {p, file_safe(scene_name), e};
  }
  const std::string e = mesh_file_extension(pattern_or_dir);
  if (!supported(e))
    throw InvalidInput(pattern_or_dir + ": a mesh sequence target is NAME.obj, NAME.ply, NAME.off or a folder" +
                       (e.empty() ? std::string(" (no such folder)") : std::string()));
  return {p.parent_path(), p.stem().string(), e};
}

std::string path_of(const Target& t, int number, int digits) {
  const std::string name = t.stem + "_" + numbered(number, digits) + "." + t.ext;
  return t.dir.empty() ? name : (t.dir / name).string();
}

}  // namespace

std::string mesh_sequence_path(const std::string& pattern_or_dir, const std::string& scene_name, int number,
                               const MeshSequenceOptions& options) {
  return path_of(target_of(pattern_or_dir, scene_name, options), number, options.digits);
}

std::vector<std::string> write_mesh_sequence(const std::string& pattern_or_dir, const ExportScene& scene,
                                             const MeshSequenceOptions& options, const ProgressCallback& progress) {
  report_progress(progress, 0.0, "checking");
  validate_export_scene(scene);
  if (options.y_up_metres && (!(scene.metres_per_unit > 0) || !std::isfinite(scene.metres_per_unit)))
    throw InvalidInput("mesh sequence: metres_per_unit must be positive and finite");
  if (options.digits < 1 || options.digits > 12) throw InvalidInput("mesh sequence: digits must be 1..12");
  const Target t = target_of(pattern_or_dir, scene.name, options);
  if (!t.dir.empty()) {
    std::error_code ec;
    if (pattern_or_dir.back() == '/' && !fs::is_directory(t.dir, ec)) {
      fs::create_directories(t.dir, ec);
      if (ec) throw IoError(t.dir.string() + ": cannot create the folder: " + ec.message());
    }
    if (!fs::is_directory(t.dir, ec)) throw IoError(t.dir.string() + ": folder does not exist");
  }
  const YUpMetres C = y_up_metres(scene);
  MeshWriteOptions wo;
  wo.binary = options.binary_ply;
  const int nf = scene.frame_count();
  std::vector<std::string> finals(static_cast<std::size_t>(nf)), temps;
  temps.reserve(static_cast<std::size_t>(nf));
  const std::string tag = std::to_string(std::random_device{}() % 1000000);
  auto remove_temps = [&] {
    std::error_code ignore;
    for (const std::string& tmp : temps) fs::remove(tmp, ignore);
  };
  try {
    Mesh frame{Points(), scene.F};
    for (int k = 0; k < nf; ++k) {
      report_progress(progress, 0.95 * k / nf, "frame " + std::to_string(k + 1) + "/" + std::to_string(nf));
      const int number = options.number_from_zero ? k : scene.first_frame + k;
      finals[static_cast<std::size_t>(k)] = path_of(t, number, options.digits);
      frame.V =
          scene.baked_vertices.empty() ? skin_frame_lbs(scene, k) : scene.baked_vertices[static_cast<std::size_t>(k)];
      if (options.y_up_metres)
        for (Eigen::Index v = 0; v < frame.V.rows(); ++v)
          frame.V.row(v) = C.point(frame.V.row(v).transpose()).transpose();
      const fs::path final_path(finals[static_cast<std::size_t>(k)]);
      // The temporary keeps the extension: write_mesh picks the format from it.
      const std::string tmp =
          (final_path.parent_path() / ("." + final_path.stem().string() + ".seq-" + tag + "." + t.ext)).string();
      temps.push_back(tmp);
      write_mesh(tmp, frame, wo);
    }
    report_progress(progress, 0.95, "renaming");
  } catch (...) {
    remove_temps();
    throw;
  }
  for (int k = 0; k < nf; ++k) {
    std::error_code ec;
    fs::rename(temps[static_cast<std::size_t>(k)], finals[static_cast<std::size_t>(k)], ec);
    if (ec) {
      std::error_code ignore;
      for (int j = k; j < nf; ++j) fs::remove(temps[static_cast<std::size_t>(j)], ignore);
      throw IoError(finals[static_cast<std::size_t>(k)] + ": cannot replace the file: " + ec.message() +
                    (k > 0 ? " (" + std::to_string(k) + " earlier frames were written)" : std::string()));
    }
  }
  if (progress) progress(1.0, "done");
  return finals;
}

}  // namespace zoo
