#pragma once
// Internal helpers of the readers and writers (mesh_io*, skeleton_io, constraints_io, skin_weights, pseudo_mesh,
// the project files): whole-file read of a regular file, atomic write, quoting file content in messages.
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>

#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/util.h"

namespace zoo::detail {

/// Default number of characters of a file's text quoted in an error message.
inline constexpr size_t kQuotedChars = 40;

/// At most `max_chars` characters of `text` (a token, a line, a JSON string from a file) for an error message:
/// non-printable bytes shown as '?', and "... (N bytes)" appended when cut, so that a hostile multi-megabyte
/// line never becomes a multi-megabyte message. Every reader quotes file content through this.
inline std::string shown(std::string_view text, size_t max_chars = kQuotedChars) {
  std::string s(text.substr(0, max_chars));
  for (char& c : s)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  if (text.size() > max_chars) s += "... (" + std::to_string(text.size()) + " bytes)";
  return s;
}

/// IoError naming `path` unless it is an existing regular file (or a link to one): a folder, a device such as
/// /dev/zero (endless), a FIFO or a socket is refused before anything is read. `what` names the role
/// ("mesh file", "skeleton file", ...).
inline void require_regular_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) {
    const int err = ec ? ec.value() : ENOENT;
    throw IoError(path + ": cannot open " + what + " (" + std::strerror(err) + ")");
  }
  if (std::filesystem::is_directory(st)) throw IoError(path + ": is a folder, not a " + what);
  if (!std::filesystem::is_regular_file(st))
    throw IoError(path + ": is not a regular file (a device, pipe or socket), not a " + what);
}

/// Whole content of a regular file (zoo::read_file_bytes); IoError "PATH: cannot open WHAT (reason)" (see
/// require_regular_file).
inline std::string read_text_file(const std::string& path, const std::string& what) {
  require_regular_file(path, what);
  return read_file_bytes(path, what);
}

/// Writes `content` to a temporary file beside `path` and renames it onto `path` once complete, so a failed
/// write never leaves a half-written file and an existing file stays intact. IoError on failure.
inline void write_text_file_atomically(const std::string& path, const std::string& content) {
  write_file_atomically(path, content);
}

}  // namespace zoo::detail
