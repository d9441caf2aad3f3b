#pragma once
// Vertex constraint files for `zooworld-cli deform`: one `index x y z` line per constrained vertex
// (its target position). Blank lines and lines starting with '#' are ignored.
#include <string>
#include <vector>

#include "zoo/mesh.h"

namespace zoo {

struct VertexConstraints {
  std::vector<int> index;  ///< #C distinct vertex indices
  Points target;           ///< #C by 3 target positions
};

/// Reads a constraint file for a mesh of `vertex_count` vertices. Throws IoError if it cannot be read,
/// ParseError ("FILE:LINE: ...") on a malformed line, an index out of range, a vertex constrained twice,
/// a non-finite coordinate, or a file without any constraint.
VertexConstraints read_constraints(const std::string& path, int vertex_count);

/// Writes the constraints atomically (temporary file + rename), full double precision.
void write_constraints(const std::string& path, const VertexConstraints& c);

}  // namespace zoo
