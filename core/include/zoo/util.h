#pragma once
// Small helpers that core, the CLI and the editor share, so that each exists once: elapsed milliseconds for
// the stats lines, ASCII lower case for extensions and option values, a whole file as bytes. Not part of the
// modelling API (nothing here knows a mesh or a rig).
#include <chrono>
#include <string>

namespace zoo {

/// Milliseconds from `t0` to now (steady clock).
inline double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// `s` with ASCII letters in lower case (other bytes, UTF-8 included, unchanged).
inline std::string ascii_lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

/// The whole file (binary-safe). IoError "PATH: cannot read WHAT: it is a folder", "PATH: cannot open WHAT
/// (reason)" or "PATH: cannot read WHAT".
/// @param[in] what  what the file is, for the message ("weights cache", "FBX file", ...)
std::string read_file_bytes(const std::string& path, const std::string& what);

}  // namespace zoo
