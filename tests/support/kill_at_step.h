#pragma once
// Fault injection for saves (issue 15): a forked child runs a save with atomic_file's step hook, which exits the
// process (no cleanup, no destructors: like kill -9) just before its n-th file-system step (zoo::FileStep), or
// throws there (a failed step: full disk, permissions). Tests run n over every step until the save completes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <set>
#include <string>

#include "zoo/atomic_file.h"
#include "zoo/error.h"

namespace zoo::test {

/// The names of the entries of `dir` (files, temporaries, folders).
inline std::set<std::string> names_in(const std::filesystem::path& dir) {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

/// Runs `save` in a child process that dies just before its file-system step number `kill_at` (0-based).
/// Returns true if the child died there, false if it completed the save first (ADD_FAILURE if it threw).
inline bool run_killed_at(int kill_at, const std::function<void()>& save) {
  const pid_t pid = fork();
  if (pid == 0) {
    int steps = 0;
    zoo::set_file_step_hook([&](zoo::FileStep, const std::string&) {
      if (steps++ == kill_at) _exit(42);
    });
    try {
      save();
    } catch (...) {
      _exit(1);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 1) << "the save threw";
  return WEXITSTATUS(status) == 42;
}

/// Runs `save` in this process with the n-th step that can fail (creating, writing or renaming a temporary)
/// throwing IoError. Returns true if the save threw that error, false if it completed with fewer such steps.
inline bool run_failing_at(int fail_at, const std::function<void()>& save) {
  int steps = 0;
  zoo::set_file_step_hook([&](zoo::FileStep s, const std::string& path) {
    if (s != zoo::FileStep::Remove && steps++ == fail_at) throw zoo::IoError(path + ": simulated failure");
  });
  bool failed = false;
  try {
    save();
  } catch (const zoo::IoError& e) {
    failed = std::string(e.what()).find("simulated failure") != std::string::npos;
    EXPECT_TRUE(failed) << e.what();
  }
  zoo::set_file_step_hook({});
  return failed;
}

/// The pid of a process that has ended (a child that exited and was reaped): what a killed save leaves in the
/// names of its temporaries.
inline int dead_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return static_cast<int>(pid);
}

}  // namespace zoo::test
