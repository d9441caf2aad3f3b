#pragma once
// Helpers shared by the tests.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "zoo_meshes.h"

namespace zoo::test {

/// Skips the current test if the zoo mesh is not there (setup not run); CI runs setup first.
#define ZOO_REQUIRE_ZOO_MESH(name)                                                                    \
  do {                                                                                                \
    if (!std::filesystem::exists(::zoo::test::zoo_mesh(name)))                                        \
      GTEST_FAIL() << "zoo mesh " << ::zoo::test::zoo_mesh(name) << " missing: run scripts/setup.sh"; \
  } while (0)

/// A fresh empty directory under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("zoo_") + (info ? info->test_suite_name() + std::string("_") + info->name() : "t");
    for (auto& c : name)
      if (c == '/') c = '_';
    path_ = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct RunResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs a shell command line, capturing stdout and stderr.
inline RunResult run_command(const std::string& cmdline) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(std::rand());
  const std::string out = (dir / ("zoo_out_" + tag)).string(), err = (dir / ("zoo_err_" + tag)).string();
  const int status = std::system((cmdline + " >" + out + " 2>" + err).c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// Runs zooworld-cli with the given argument string.
inline RunResult run_cli(const std::string& args) { return run_command(std::string(ZOO_CLI_PATH) + " " + args); }

// Expects `fn` to throw E; returns its message (empty, and a test failure, if it did not throw E).
template <class E, class Fn>
std::string message_of(Fn&& fn) {
  try {
    fn();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw the wrong exception type: " << e.what();
    return {};
  }
  ADD_FAILURE() << "did not throw";
  return {};
}

}  // namespace zoo::test
