#pragma once
// Internal helpers of the readers and writers (skeleton_io, pseudo_mesh, the project files): whole-file read
// and atomic write.
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <unistd.h>

#include "zoo/atomic_file.h"
#include "zoo/error.h"

namespace zoo::detail {

/// Whole content of a file; IoError "PATH: cannot open WHAT (reason)".
inline std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open " + what + " (" + std::strerror(errno) + ")");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError(path + ": cannot read " + what);
  return ss.str();
}

/// Writes `content` to a temporary file beside `path` and renames it onto `path` once complete, so a failed
/// write never leaves a half-written file and an existing file stays intact. IoError on failure.
inline void write_text_file_atomically(const std::string& path, const std::string& content) {
  write_file_atomically(path, content);
}

}  // namespace zoo::detail
