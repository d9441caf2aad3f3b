#include "project_files.h"

namespace zoo {

namespace fs = std::filesystem;

namespace detail {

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

}  // namespace zoo
