#pragma once
// Errors thrown by the core. Every message names the file, line or item at fault, e.g.
//   "skeleton.txt:7: parent 'spine.099' of joint 'thigh.L' is not defined".
// The CLI prints what() on stderr and exits non-zero; the editor shows it in a dialog.
#include <stdexcept>
#include <string>

namespace zoo {

/// Base of every exception the core throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file could not be opened, read or written (missing, permissions, disk full).
class IoError : public Error {
 public:
  using Error::Error;
};

/// A file was read but its content is malformed. The message starts with "FILE:LINE: ".
class ParseError : public Error {
 public:
  ParseError(const std::string& file, int line, const std::string& what)
      : Error(format(file, line, what)), file_(file), line_(line) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& what) {
    std::string m = file;
    if (line > 0) m.append(":").append(std::to_string(line));
    m.append(": ").append(what);
    return m;
  }
  std::string file_;
  int line_ = 0;
};

/// Data handed to the core is unusable (NaN, empty mesh, unknown joint, bad option value, ...).
class InvalidInput : public Error {
 public:
  using Error::Error;
};

/// A long operation was cancelled through its progress callback.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace zoo
