#include "zoo/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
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

void remove_quietly(const std::string& tmp) { ::unlink(tmp.c_str()); }

Temporary write_temporary(const std::string& path, std::string_view bytes) {
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(path + ": cannot write: folder '" + dir.string() + "' does not exist");
  if (fs::is_directory(target, ec)) throw IoError(path + ": cannot write: it is a folder");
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
  if (::rename(t.tmp.c_str(), t.target.c_str()) != 0) {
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
  if (::rename(t.tmp.c_str(), t.target.c_str()) != 0) {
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
    if (::rename(done[i].tmp.c_str(), done[i].target.c_str()) != 0) {
      const int err = errno;
      for (std::size_t j = i; j < done.size(); ++j) remove_quietly(done[j].tmp);
      throw IoError(done[i].target + ": cannot replace the file: " + std::strerror(err) +
                    (i > 0 ? " (" + done[0].target + " was already replaced)" : std::string()));
    }
  }
}

}  // namespace zoo
