#pragma once
// Internal helpers of skeleton_io.cpp and pseudo_mesh.cpp: whole-file read and atomic write of text files.
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <unistd.h>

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
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp" +
                                                std::to_string(::getpid()) + "_" + std::to_string(++counter));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path + ": cannot create file (" + std::strerror(errno) + ")");
    out << content;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw IoError(path + ": cannot write file");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw IoError(path + ": cannot replace file (" + ec.message() + ")");
  }
}

}  // namespace zoo::detail
