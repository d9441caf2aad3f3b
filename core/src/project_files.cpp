#include "project_files.h"

#include "text_file_util.h"
#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/project.h"

namespace zoo {

namespace fs = std::filesystem;

namespace detail {

std::function<void(std::string_view)>& project_save_hook() {
  static std::function<void(std::string_view)> hook;
  return hook;
}

void call_project_save_hook(std::string_view step) {
  if (project_save_hook()) project_save_hook()(step);
}

void write_with_save_hook(const std::string& path, std::string_view data, std::string_view step) {
  write_file_durably(path, data, [step] { call_project_save_hook(step); });
}

std::string read_whole_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw IoError(path + ": cannot read " + what + ": it is a folder");
  return read_text_file(path, what);  // binary-safe: the weights sidecar is read with it too
}

std::string relative_to(const fs::path& file, const fs::path& dir) {
  const fs::path f = fs::absolute(file).lexically_normal();
  const fs::path d = fs::absolute(dir).lexically_normal();
  const fs::path rel = f.lexically_relative(d);
  return rel.empty() ? f.generic_string() : rel.generic_string();
}

fs::path project_dir(const std::string& project_path) {
  return fs::absolute(fs::path(project_path)).lexically_normal().parent_path();
}

}  // namespace detail

void set_project_save_hook_for_testing(std::function<void(std::string_view step)> hook) {
  detail::project_save_hook() = std::move(hook);
}

}  // namespace zoo
