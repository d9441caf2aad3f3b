#include "zoo/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <cstdlib>
#include <random>

#include "zoo/error.h"

namespace zoo {

namespace {

namespace fs = std::filesystem;

// A complete temporary beside `target`, not yet renamed.
struct Temporary {
  std::string target;
  std::string tmp;
};

std::function<void(FileStep, const std::string&)>& step_hook() {
  static std::function<void(FileStep, const std::string&)> hook;
  return hook;
}

void step(FileStep s, const std::string& path) {
  if (step_hook()) step_hook()(s, path);
}

void remove_quietly(const std::string& tmp) { ::unlink(tmp.c_str()); }

/// Renames, through the fault-injection hook.
/// Renames `from` onto `to`; a failing step hook (fault injection) counts as a failed rename: `from` is removed.
int rename_file(const std::string& from, const std::string& to) {
  try {
    step(FileStep::Rename, to);
  } catch (...) {
    ::unlink(from.c_str());
    throw;
  }
  return ::rename(from.c_str(), to.c_str());
}

/// If `f` is a temporary ".NAME.tmp-PID-..." of a process that no longer runs (a killed save), NAME; else empty.
std::string stale_temporary_target(const std::string& f) {
  const size_t tag = f.rfind(".tmp-");
  if (f.size() < 2 || f[0] != '.' || tag == std::string::npos || tag < 2) return {};
  const long pid = std::strtol(f.c_str() + tag + 5, nullptr, 10);
  if (pid <= 0 || pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) return {};
  return f.substr(1, tag - 1);
}

/// Removes the stale temporaries in `dir` whose target name satisfies `is_target`.
template <class Pred>
void remove_stale_temporaries(const fs::path& dir, Pred&& is_target) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string f = it->path().filename().string();
    if (f.empty() || f[0] != '.') continue;
    const std::string target = stale_temporary_target(f);
    if (target.empty() || !is_target(target)) continue;
    step(FileStep::Remove, it->path().string());
    remove_quietly(it->path().string());
  }
}

Temporary write_temporary(const std::string& path, std::string_view bytes) {
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(path + ": cannot write: folder '" + dir.string() + "' does not exist");
  if (fs::is_directory(target, ec)) throw IoError(path + ": cannot write: it is a folder");
  const std::string name = target.filename().string();
  remove_stale_temporaries(dir, [&](const std::string& t) { return t == name; });
  step(FileStep::CreateTemporary, path);
  static std::atomic<unsigned> counter{0};
  static const unsigned salt = std::random_device{}();
  std::string tmp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    tmp = (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                  std::to_string(salt % 100000) + "-" + std::to_string(counter.fetch_add(1))))
              .string();
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);  // umask applies
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) throw IoError(path + ": cannot create a file in '" + dir.string() + "': " + std::strerror(errno));
  auto fail = [&](const std::string& what, int err) {
    if (fd >= 0) ::close(fd);
    remove_quietly(tmp);
    throw IoError(path + ": " + what + ": " + std::strerror(err));
  };
  try {
    step(FileStep::Write, path);
  } catch (...) {
    ::close(fd);
    remove_quietly(tmp);
    throw;
  }
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed", errno);
    }
    if (n == 0) fail("write failed", EIO);
    done += static_cast<std::size_t>(n);
  }
  struct stat st;  // a replaced file keeps its mode
  if (::stat(path.c_str(), &st) == 0) ::fchmod(fd, st.st_mode & 07777);
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) fail("sync failed", errno);
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) fail("close failed", errno);
  return {path, tmp};
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view bytes) {
  const Temporary t = write_temporary(path, bytes);
  if (rename_file(t.tmp, t.target) != 0) {
    const int err = errno;
    remove_quietly(t.tmp);
    throw IoError(path + ": cannot replace the file: " + std::strerror(err));
  }
}

void write_file_durably(const std::string& path, std::string_view bytes, const std::function<void()>& before_rename) {
  const Temporary t = write_temporary(path, bytes);
  if (before_rename) {
    try {
      before_rename();
    } catch (...) {
      remove_quietly(t.tmp);
      throw;
    }
  }
  if (rename_file(t.tmp, t.target) != 0) {
    const int err = errno;
    remove_quietly(t.tmp);
    throw IoError(path + ": cannot replace the file: " + std::strerror(err));
  }
  const fs::path dir = fs::path(path).parent_path();
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);  // best effort: some file systems do not sync folders
    ::close(fd);
  }
}

void write_files_atomically(const std::vector<AtomicFile>& files) {
  std::vector<Temporary> done;
  done.reserve(files.size());
  try {
    for (const AtomicFile& f : files) done.push_back(write_temporary(f.path, f.bytes));
  } catch (...) {
    for (const Temporary& t : done) remove_quietly(t.tmp);
    throw;
  }
  for (std::size_t i = 0; i < done.size(); ++i) {
    if (rename_file(done[i].tmp, done[i].target) != 0) {
      const int err = errno;
      for (std::size_t j = i; j < done.size(); ++j) remove_quietly(done[j].tmp);
      throw IoError(done[i].target + ": cannot replace the file: " + std::strerror(err) +
                    (i > 0 ? " (" + done[0].target + " was already replaced)" : std::string()));
    }
  }
}

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string content_name(const std::string& prefix, std::string_view bytes, const std::string& suffix) {
  static const char* hex = "0123456789abcdef";
  std::string name = prefix;
  const std::uint64_t h = fnv1a64(bytes);
  for (int shift = 60; shift >= 0; shift -= 4) name += hex[(h >> shift) & 15];
  return name + suffix;
}

namespace {

bool is_content_name(const std::string& f, const std::string& prefix, const std::string& suffix) {
  if (f.size() != prefix.size() + 16 + suffix.size() || f.rfind(prefix, 0) != 0 ||
      f.compare(f.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  return f.substr(prefix.size(), 16).find_first_not_of("0123456789abcdef") == std::string::npos;
}

/// True if `path` is a regular file holding exactly `bytes` (read in chunks: a large sidecar is not copied).
bool holds_bytes(const std::string& path, std::string_view bytes) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || fs::file_size(path, ec) != bytes.size() || ec) return false;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  char buf[65536];
  std::size_t at = 0;
  bool same = true;
  while (same) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    const auto k = static_cast<std::size_t>(n);
    same = at + k <= bytes.size() && std::memcmp(buf, bytes.data() + at, k) == 0;
    at += k;
  }
  ::close(fd);
  return same && at == bytes.size();
}

}  // namespace

std::vector<std::string> content_named_files(const std::string& dir, const std::string& prefix,
                                             const std::string& suffix) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir.empty() ? fs::path(".") : fs::path(dir), ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string f = it->path().filename().string();
    if (is_content_name(f, prefix, suffix)) out.push_back(dir.empty() ? f : (fs::path(dir) / f).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void write_file_with_sidecar(const std::string& main_path, std::string_view main_bytes, const std::string& sidecar_path,
                             std::string_view sidecar_bytes, const std::string& stale_prefix,
                             const std::string& stale_suffix, const std::vector<std::string>& also_stale) {
  const fs::path side(sidecar_path.empty() ? main_path : sidecar_path);
  std::error_code ec;
  bool sidecar_existed = true;
  if (!sidecar_path.empty()) {
    // 1. The sidecar under its content name: the same bytes may already be there (then they are left alone).
    sidecar_existed = fs::exists(side, ec);
    if (!holds_bytes(sidecar_path, sidecar_bytes)) write_file_durably(sidecar_path, sidecar_bytes);
  }
  // 2. The main file, which refers to it.
  try {
    write_file_durably(main_path, main_bytes);
  } catch (...) {
    if (!sidecar_existed) {
      step(FileStep::Remove, sidecar_path);
      remove_quietly(sidecar_path);
    }
    throw;
  }
  // 3. The main file's older sidecars: no current main file refers to them any more.
  fs::path dir = side.parent_path();
  if (dir.empty()) dir = ".";
  const std::string keep = sidecar_path.empty() ? std::string() : side.filename().string();
  auto is_sidecar = [&](const std::string& f) {
    return is_content_name(f, stale_prefix, stale_suffix) ||
           std::find(also_stale.begin(), also_stale.end(), f) != also_stale.end();
  };
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string f = it->path().filename().string();
    if (f == keep || !is_sidecar(f)) continue;
    step(FileStep::Remove, it->path().string());
    remove_quietly(it->path().string());
  }
  remove_stale_temporaries(dir, is_sidecar);  // of sidecars a killed save was writing
}

void set_file_step_hook(std::function<void(FileStep step, const std::string& path)> hook) {
  step_hook() = std::move(hook);
}

}  // namespace zoo
