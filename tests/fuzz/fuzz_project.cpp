// libFuzzer target: the project loader (JSON bounds, every field's validation, the animation) and the weights
// sidecar reader. The mesh file need not exist (require_mesh_file = false).
#include "fuzz_support.h"
#include "zoo/project.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = zoo::fuzz::scratch_file(data, size, ".zoo");
  zoo::ProjectLoadOptions options;
  options.require_mesh_file = false;
  zoo::fuzz::expect_only_zoo_errors([&] { (void)zoo::load_project(path, options); });
  zoo::fuzz::expect_only_zoo_errors([&] { (void)zoo::read_weights_sidecar(path); });
  return 0;
}
