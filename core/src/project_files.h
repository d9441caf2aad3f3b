#pragma once
// Internal: the file side shared by the project's JSON and its weights sidecar: the save hook for tests, the
// durable write through it, whole-file reads, and paths relative to the project's folder.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace zoo::detail {

/// The hook set by set_project_save_hook_for_testing (empty when none).
std::function<void(std::string_view)>& project_save_hook();
/// Calls the hook, if any, with `step`.
void call_project_save_hook(std::string_view step);
/// The project's durable write (zoo/atomic_file.h), with the test hook called as `step` before the rename.
void write_with_save_hook(const std::string& path, std::string_view data, std::string_view step);
/// The whole file (binary-safe); IoError naming the file, also when it is a folder.
std::string read_whole_file(const std::string& path, const std::string& what);
/// Relative path of `file` seen from `dir` (both made absolute lexically), generic separators.
std::string relative_to(const std::filesystem::path& file, const std::filesystem::path& dir);
/// The folder of a project file, absolute.
std::filesystem::path project_dir(const std::string& project_path);

}  // namespace zoo::detail
