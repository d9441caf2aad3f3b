// libFuzzer target: one mesh parser (ZOO_FUZZ_EXT: off, obj, ply, stl), from memory, exactly as read_mesh runs it.
#include <string_view>

#include "fuzz_support.h"
#include "mesh_io_detail.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  zoo::fuzz::expect_only_zoo_errors([&] {
    zoo::MeshReadReport report;
    const zoo::Mesh m = zoo::detail::parse_mesh_data(
        "fuzz." ZOO_FUZZ_EXT, ZOO_FUZZ_EXT, std::string_view(reinterpret_cast<const char*>(data), size), report);
    zoo::validate_mesh(m, "fuzz");  // what read_mesh checks last: a parser must never hand on a bad mesh
  });
  return 0;
}
