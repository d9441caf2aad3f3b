// libFuzzer target: both skeleton formats (the format detection, then each parser on the same text).
#include <string>

#include "fuzz_support.h"
#include "zoo/skeleton_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  zoo::fuzz::expect_only_zoo_errors([&] { (void)zoo::detect_skeleton_format(text); });
  zoo::fuzz::expect_only_zoo_errors([&] { (void)zoo::parse_skeleton_text(text, "fuzz.txt"); });
  zoo::fuzz::expect_only_zoo_errors([&] { (void)zoo::parse_pinocchio_skeleton(text, "fuzz.out"); });
  return 0;
}
