// The OFF reader (mesh_io.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh_io_detail.h"

namespace zoo::detail {

// ---------------------------------------------------------------------------------------------------------
// OFF: header "OFF" ([ST][C][N]OFF accepted: their extra per-vertex columns are ignored) alone on its line
// or followed by the counts; counts "nv nf [ne]" (ne ignored); nv vertex lines "x y z [extra...]"; nf face
// lines "n i0 ... i(n-1) [colour...]". '#' starts a comment, blank lines are skipped, CRLF is fine.

Mesh parse_off(const std::string& path, std::string_view text, MeshReadReport& report) {
  report.format = "OFF";
  Lines lines(text);
  std::vector<std::string_view> tok;
  std::string_view line;
  auto next_tokens = [&]() -> bool {
    while (lines.next(line)) {
      tokenize(line, tok, true);
      if (!tok.empty()) return true;
    }
    return false;
  };
  if (text.empty()) throw ParseError(path, 0, "empty file");
  if (!next_tokens()) throw ParseError(path, 0, "no OFF header: the file holds only blank lines or comments");
  {
    const std::string_view h = tok[0];
    const bool is_off = h.size() >= 3 && h.substr(h.size() - 3) == "OFF";
    std::string_view prefix = is_off ? h.substr(0, h.size() - 3) : std::string_view();
    if (is_off && prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
    if (is_off && !prefix.empty() && prefix.front() == 'C') prefix.remove_prefix(1);
    if (is_off && !prefix.empty() && prefix.front() == 'N') prefix.remove_prefix(1);
    if (!is_off) throw ParseError(path, lines.number(), "expected the OFF header, found '" + shown(h) + "'");
    if (!prefix.empty())
      throw ParseError(path, lines.number(), "unsupported OFF variant '" + shown(h) + "' (only 3D [ST][C][N]OFF)");
    if (tok.size() >= 2 && tok[1] == "BINARY") throw ParseError(path, lines.number(), "binary OFF is not supported");
    tok.erase(tok.begin());
  }
  if (tok.empty() && !next_tokens())
    throw ParseError(path, lines.number(), "file ends before the vertex and face counts");
  if (tok.size() < 2 || tok.size() > 3)
    throw ParseError(path, lines.number(),
                     "expected the counts 'vertices faces [edges]', found " + std::to_string(tok.size()) + " value(s)");
  long long counts[2] = {0, 0};
  for (size_t k = 0; k < tok.size(); ++k) {
    long long c = 0;
    if (!parse_int(tok[k], c) || c < 0 || c > std::numeric_limits<int>::max())
      throw ParseError(
          path, lines.number(),
          "count '" + shown(tok[k]) + "' is not a non-negative integer (expected 'vertices faces [edges]')");
    if (k < 2) counts[k] = c;  // the edge count is ignored
  }
  const long long nv = counts[0], nf = counts[1];
  const int counts_line = lines.number();
  if (nv == 0) throw ParseError(path, counts_line, "the header announces no vertices");
  if (nf == 0) throw ParseError(path, counts_line, "the header announces no faces (point clouds are not meshes)");

  std::vector<double> xyz;
  xyz.reserve(3 * safe_reserve(nv, text.size() - lines.position(), 6));
  for (long long i = 0; i < nv; ++i) {
    if (!next_tokens())
      throw ParseError(path, lines.number(),
                       "file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices (truncated?)");
    if (tok.size() < 3)
      throw ParseError(
          path, lines.number(),
          "vertex " + std::to_string(i) + ": expected 'x y z', found " + std::to_string(tok.size()) + " value(s)");
    for (int k = 0; k < 3; ++k) {
      double x = 0;
      if (!parse_double(tok[k], x))
        throw ParseError(path, lines.number(), "vertex " + std::to_string(i) + ": " + not_a_number(tok[k]));
      if (!std::isfinite(x))
        throw ParseError(path, lines.number(),
                         "vertex " + std::to_string(i) + " has a non-finite coordinate '" + shown(tok[k]) + "'");
      xyz.push_back(x);
    }
  }
  FaceSink faces(report);
  faces.reserve(safe_reserve(nf, text.size() - lines.position(), 6));
  std::vector<int> idx;
  for (long long f = 0; f < nf; ++f) {
    if (!next_tokens())
      throw ParseError(path, lines.number(),
                       "file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces (truncated?)");
    auto face = [f] { return "face " + std::to_string(f); };
    // The first "face" line looking like a vertex line means the header's vertex count is too small.
    auto hint = [&]() -> std::string {
      double x;
      if (f != 0 || tok.size() != 3 ||
          !std::all_of(tok.begin(), tok.end(), [&](std::string_view t) { return parse_double(t, x); }))
        return {};
      return " (a vertex line? the vertex count in the header, " + std::to_string(nv) + ", may be too small)";
    };
    long long n = 0;
    if (!parse_int(tok[0], n))
      throw ParseError(path, lines.number(),
                       face() + ": vertex count '" + shown(tok[0]) + "' is not an integer" + hint());
    if (n < 3)
      throw ParseError(path, lines.number(),
                       face() + " has " + std::to_string(n) + " vertices (at least 3 needed)" + hint());
    if (static_cast<long long>(tok.size()) - 1 < n)
      throw ParseError(path, lines.number(),
                       face() + ": expects " + std::to_string(n) + " vertex indices, found " +
                           std::to_string(tok.size() - 1) + hint());
    idx.resize(static_cast<size_t>(n));
    for (long long k = 0; k < n; ++k) {
      long long v = 0;
      if (!parse_int(tok[static_cast<size_t>(k) + 1], v))
        throw ParseError(path, lines.number(),
                         face() + ": vertex index '" + shown(tok[static_cast<size_t>(k) + 1]) + "' is not an integer");
      if (v < 0 || v >= nv)
        throw ParseError(path, lines.number(),
                         face() + " refers to vertex " + std::to_string(v) + ", but there are only " +
                             std::to_string(nv) + " vertices (0.." + std::to_string(nv - 1) + ")");
      idx[static_cast<size_t>(k)] = static_cast<int>(v);
    }
    // Values after the indices are an optional face colour: ignored.
    faces.add(idx.data(), static_cast<int>(n));
  }
  if (next_tokens())
    throw ParseError(path, lines.number(),
                     "unexpected data after the last of " + std::to_string(nf) +
                         " faces (is the face count in the header too small?)");
  require_faces(path, faces, report);
  return Mesh{to_points(xyz), faces.take()};
}

}  // namespace zoo::detail
