#pragma once
// Shared by the libFuzzer targets: what a parser may do with any input (return, or throw a zoo::Error) and a
// scratch file for readers that take a path. Anything else (another exception, a crash, a sanitizer report,
// a leak, a timeout) is a finding; reproduce with `./fuzz_TARGET CRASH_FILE` and add the file to
// tests/data/bad/ with its expected message in MANIFEST.tsv.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "zoo/error.h"

namespace zoo::fuzz {

/// Runs `parse`; a zoo::Error is the parser refusing the input (fine), any other exception aborts (a finding).
template <class Fn>
void expect_only_zoo_errors(Fn&& parse) {
  try {
    parse();
  } catch (const zoo::Error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not a zoo::Error: %s\n", e.what());
    std::abort();
  }
}

/// `data` written to a per-process scratch file with extension `ext`; returns its path.
inline std::string scratch_file(const uint8_t* data, size_t size, const std::string& ext) {
  const std::string path = "/tmp/zoo_fuzz_" + std::to_string(::getpid()) + ext;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace zoo::fuzz
