// libFuzzer target: the small text readers that take a path: constraints (a 110-vertex mesh) and Pinocchio's
// attachment.out (110 vertices, 2 bones), as the corpus's base project has them.
#include "fuzz_support.h"
#include "zoo/constraints_io.h"
#include "zoo/skin_weights.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = zoo::fuzz::scratch_file(data, size, ".txt");
  zoo::fuzz::expect_only_zoo_errors([&] { (void)zoo::read_constraints(path, 110); });
  zoo::fuzz::expect_only_zoo_errors([&] { (void)zoo::read_attachment(path, 110, 2); });
  return 0;
}
