#pragma once
// Where the zoo meshes are (examples/zoo/meshes, extracted by setup): for tests, benchmarks and the interop
// programs alike (no GoogleTest here).
#include <string>

namespace zoo::test {

/// Path of a zoo mesh extracted by examples/fetch_zoo.sh (setup), e.g. zoo_mesh("cow").
inline std::string zoo_mesh(const std::string& name) { return std::string(ZOO_ZOO_MESH_DIR) + "/" + name + ".off"; }

}  // namespace zoo::test
