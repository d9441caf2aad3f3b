#include "zoo/constraints_io.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "text_file_util.h"
#include "zoo/atomic_file.h"
#include "zoo/error.h"

namespace zoo {

VertexConstraints read_constraints(const std::string& path, int vertex_count) {
  detail::require_regular_file(path, "constraint file");
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot open constraint file");
  VertexConstraints c;
  std::vector<Vec3> targets;
  std::unordered_map<int, int> first_line;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    std::istringstream ss(line);
    std::string tok[4], extra;
    if (!(ss >> tok[0] >> tok[1] >> tok[2] >> tok[3]))
      throw ParseError(path, lineno, "expected 'index x y z', got '" + detail::shown(line) + "'");
    if (ss >> extra) throw ParseError(path, lineno, "unexpected '" + detail::shown(extra) + "' after 'index x y z'");
    long idx = 0;
    try {
      size_t used = 0;
      idx = std::stol(tok[0], &used);
      if (used != tok[0].size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw ParseError(path, lineno, "vertex index '" + detail::shown(tok[0]) + "' is not a whole number");
    }
    if (idx < 0 || idx >= vertex_count)
      throw ParseError(path, lineno,
                       "vertex index " + detail::shown(tok[0]) + " is out of range (the mesh has " +
                           std::to_string(vertex_count) + " vertices)");
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      try {
        size_t used = 0;
        p[k] = std::stod(tok[k + 1], &used);
        if (used != tok[k + 1].size()) throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw ParseError(path, lineno, "coordinate '" + detail::shown(tok[k + 1]) + "' is not a number");
      }
      if (!std::isfinite(p[k]))
        throw ParseError(path, lineno, "coordinate '" + detail::shown(tok[k + 1]) + "' is not finite");
    }
    const auto [it, fresh] = first_line.emplace(static_cast<int>(idx), lineno);
    if (!fresh)
      throw ParseError(
          path, lineno,
          "vertex " + detail::shown(tok[0]) + " is already constrained on line " + std::to_string(it->second));
    c.index.push_back(static_cast<int>(idx));
    targets.push_back(p);
  }
  if (c.index.empty()) throw ParseError(path, 0, "no constraint in the file (expected 'index x y z' lines)");
  c.target.resize(static_cast<Eigen::Index>(targets.size()), 3);
  for (size_t k = 0; k < targets.size(); ++k) c.target.row(static_cast<Eigen::Index>(k)) = targets[k].transpose();
  return c;
}

void write_constraints(const std::string& path, const VertexConstraints& c) {
  if (c.target.rows() != static_cast<Eigen::Index>(c.index.size()) || !c.target.allFinite())
    throw InvalidInput(path + ": constraints to write are inconsistent or non-finite");
  std::string text = "# vertex-index x y z (target position), one constrained vertex per line\n";
  char buf[160];
  for (size_t k = 0; k < c.index.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    std::snprintf(buf, sizeof buf, "%d %.17g %.17g %.17g\n", c.index[k], c.target(r, 0), c.target(r, 1),
                  c.target(r, 2));
    text += buf;
  }
  write_file_atomically(path, text);
}

}  // namespace zoo
