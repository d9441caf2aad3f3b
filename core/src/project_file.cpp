// load_project and save_project: the project file and its weights sidecar on disk (saves that land together:
// the sidecar under its content name, which the JSON names, with its checksum). The JSON itself is
// project_json_read.cpp / project_json_write.cpp.
#include <filesystem>

#include "fnv_hash.h"
#include "json_reader.h"
#include "project_files.h"
#include "project_json.h"
#include "text_file_util.h"
#include "weights_sidecar.h"
#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/project.h"
#include "zoo/util.h"

namespace zoo {

namespace fs = std::filesystem;

namespace {

/// Reads the sidecar the project JSON names into p.weights, or warns why not (missing, from another save,
/// damaged with ignore_damaged_weights); warns also when the weights read are stale.
void load_weights_cache(const std::string& path, const detail::ProjectJson& pj, const ProjectLoadOptions& options,
                        Project& p, ProjectLoadReport* report) {
  auto warn = [&](const std::string& s) {
    if (report) report->warnings.push_back(s);
  };
  const std::string sp = (detail::project_dir(path) / pj.cache_name).string();
  std::error_code ec;
  // Imported weights exist only in the sidecar: without it (or with another save's) they cannot be recomputed,
  // so that is an error naming the project, not a silent switch to bone heat.
  const bool imported = p.weights_source == WeightsSource::Imported && !options.ignore_damaged_weights;
  if (!fs::exists(sp, ec)) {
    if (imported)
      throw IoError(path + ": /weights/cache: the imported weights " + sp +
                    " are missing (copy it with the project, "
                    "or import the weights again)");
    warn(sp + ": the weights cache is missing; the weights will be recomputed");
    return;
  }
  std::optional<CachedWeights> cw;
  std::uint64_t checksum = 0;
  try {
    cw = read_weights_sidecar(sp, &checksum);
  } catch (const Error& e) {
    if (!options.ignore_damaged_weights) throw;  // the message names the sidecar
    warn(std::string(e.what()) + "; the weights will be recomputed");
  }
  if (!cw) return;
  const std::string& expected = pj.cache_checksum;
  if (!expected.empty() && detail::hex64(checksum) != expected && imported)
    throw ParseError(path, 0,
                     "/weights/cache_checksum: the imported weights " + sp +
                         " belong to another save of the "
                         "project (checksum " +
                         detail::hex64(checksum) + ", the project expects " + expected + ")");
  if (!expected.empty() && detail::hex64(checksum) != expected) {
    warn(sp + ": the weights cache belongs to another save of the project (checksum " + detail::hex64(checksum) +
         ", the project expects " + expected +
         "; an interrupted save?); it is ignored and the weights "
         "will be recomputed");
    return;
  }
  p.weights = std::move(*cw);
  if (p.weights->fingerprint.bone_count != p.skeleton.bone_count() ||
      p.weights->fingerprint.skeleton_hash != skeleton_fingerprint_hash(p.skeleton))
    warn(sp + ": the cached weights are stale: the skeleton changed since they were computed");
  else if (p.weights->fingerprint.settings_hash != weights_settings_hash(p.weights_source, p.bone_heat))
    warn(sp + ": the cached weights are stale: the weight settings changed since they were computed");
}

}  // namespace

Project load_project(const std::string& path, const ProjectLoadOptions& options, ProjectLoadReport* report) {
  const std::string text = detail::read_text_file(path, "project");
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ParseError(path, 0, "empty file, not a ZooWorld project");
  const nlohmann::json root = detail::parse_json_file_text(path, text);
  detail::ProjectJson pj = detail::project_from_json(root, path, options);
  if (!pj.cache_name.empty()) load_weights_cache(path, pj, options, pj.project, report);
  return std::move(pj.project);
}

std::string save_project(const std::string& path, const Project& p) {
  // Everything that can fail on the data is done before any file is touched.
  std::string sidecar;
  std::uint64_t checksum = 0;
  if (p.weights) {
    if (p.weights->fingerprint.bone_count != p.skeleton.bone_count())
      throw InvalidInput("save_project " + path + ": the cached weights are for " +
                         std::to_string(p.weights->fingerprint.bone_count) + " bones, the skeleton has " +
                         std::to_string(p.skeleton.bone_count()));
    sidecar = detail::weights_sidecar_bytes(*p.weights);
    checksum = detail::weights_sidecar_checksum(sidecar);
  }
  const std::string text = format_project_json(path, p, checksum);
  // A project that cannot be written (its path is a folder, its folder is missing) must not cost the sidecar
  // that the existing project uses: refuse before touching either.
  {
    std::error_code ec;
    const fs::path dir = fs::absolute(fs::path(path)).parent_path();
    if (fs::is_directory(path, ec)) throw IoError(path + ": cannot save the project: it is a folder");
    if (!fs::is_directory(dir, ec))
      throw IoError(path + ": cannot save the project: folder '" + dir.string() + "' does not exist");
  }
  // The sidecar under its content name (the JSON refers to it), then the JSON, then the project's other
  // sidecars (content-named ones of earlier saves, the older fixed name) go: zoo/atomic_file.h.
  const std::string sp = p.weights ? weights_sidecar_path(path, checksum) : std::string();
  const std::string name = fs::path(path).filename().string();
  write_file_with_sidecar(path, text, sp, sidecar, name + ".", ".weights", {name + ".weights"});
  return sp;
}

}  // namespace zoo
