#pragma once
// Internal: the file side shared by the project's JSON and its weights sidecar: paths relative to the
// project's folder.
#include <filesystem>
#include <string>

namespace zoo::detail {

/// Relative path of `file` seen from `dir` (both made absolute lexically), generic separators.
std::string relative_to(const std::filesystem::path& file, const std::filesystem::path& dir);
/// The folder of a project file, absolute.
std::filesystem::path project_dir(const std::string& project_path);

}  // namespace zoo::detail
