// The pieces every mesh reader shares (mesh_io_detail.h).
#include <algorithm>
#include <charconv>
#include <cstring>

#include "mesh_io_detail.h"

namespace zoo::detail {

/// Parses a whole token as a double (a leading '+' allowed). Returns false if it is not a number or out
/// of range; NaN and infinities parse (the caller rejects them with a message naming the vertex).
bool parse_double(std::string_view t, double& out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

std::string not_a_number(std::string_view t) {
  std::string_view n = t;
  if (!n.empty() && (n.front() == '+' || n.front() == '-')) n.remove_prefix(1);
  double x = 0;
  const auto r = std::from_chars(n.data(), n.data() + n.size(), x);
  if (r.ec == std::errc::result_out_of_range && r.ptr == n.data() + n.size())
    return "'" + shown(t) + "' is not a finite number (beyond the range of a double)";
  return "'" + shown(t) + "' is not a number";
}

/// Parses a whole token as a signed 64-bit integer (a leading '+' allowed).
bool parse_int(std::string_view t, long long& out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

Lines::Lines(std::string_view text, size_t start) : text_(text), pos_(start) {
  if (start == 0 && text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte-order mark
}

bool Lines::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  const size_t end = text_.find('\n', pos_);
  const size_t stop = end == std::string_view::npos ? text_.size() : end;
  line = text_.substr(pos_, stop - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = end == std::string_view::npos ? text_.size() : end + 1;
  ++number_;
  return true;
}

void tokenize(std::string_view line, std::vector<std::string_view>& tokens, bool hash_comments) {
  tokens.clear();
  if (hash_comments) {
    const size_t h = line.find('#');
    if (h != std::string_view::npos) line = line.substr(0, h);
  }
  size_t i = 0;
  const size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\f' || line[i] == '\v')) ++i;
    if (i >= n) break;
    size_t j = i;
    while (j < n && !(line[j] == ' ' || line[j] == '\t' || line[j] == '\r' || line[j] == '\f' || line[j] == '\v')) ++j;
    tokens.push_back(line.substr(i, j - i));
    i = j;
  }
}

/// How many items to reserve for `count` announced by a header, given the bytes left to hold them
/// (never trust a count in a possibly truncated or hostile file with a huge allocation).
size_t safe_reserve(long long count, size_t bytes_left, size_t min_bytes_per_item) {
  const long long cap = static_cast<long long>(bytes_left / std::max<size_t>(1, min_bytes_per_item)) + 1;
  return static_cast<size_t>(std::clamp<long long>(count, 0, cap));
}

void FaceSink::add(const int* idx, int n) {
  auto repeats_a_vertex = [&] {
    if (n <= 16) {
      for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b)
          if (idx[a] == idx[b]) return true;
      return false;
    }
    std::vector<int> s(idx, idx + n);
    std::sort(s.begin(), s.end());
    return std::adjacent_find(s.begin(), s.end()) != s.end();
  };
  if (repeats_a_vertex()) {
    ++report_.dropped_faces;
    return;
  }
  if (n > 3) ++report_.triangulated_polygons;
  for (int k = 1; k + 1 < n; ++k) {
    tris_.push_back(idx[0]);
    tris_.push_back(idx[k]);
    tris_.push_back(idx[k + 1]);
  }
}

Triangles FaceSink::take() const {
  Triangles F(static_cast<Eigen::Index>(tris_.size() / 3), 3);
  std::copy(tris_.begin(), tris_.end(), F.data());
  return F;
}

Points to_points(const std::vector<double>& xyz) {
  Points V(static_cast<Eigen::Index>(xyz.size() / 3), 3);
  std::copy(xyz.begin(), xyz.end(), V.data());
  return V;
}

void require_faces(const std::string& path, const FaceSink& faces, const MeshReadReport& report) {
  if (faces.triangle_count() == 0) {
    if (report.dropped_faces > 0)
      throw ParseError(path, 0,
                       "no face left after dropping " + std::to_string(report.dropped_faces) +
                           " degenerate face(s) that use a vertex twice");
    throw ParseError(path, 0, "contains no faces (point clouds and line sets are not meshes)");
  }
}

size_t PositionWelder::Hash::operator()(const Key& k) const {
  uint64_t h = 1469598103934665603ull;
  for (uint64_t x : k.b) h = (h ^ x) * 1099511628211ull ^ (x >> 29);
  return static_cast<size_t>(h);
}

int PositionWelder::index(double x, double y, double z) {
  Key k;
  const double v[3] = {x == 0 ? 0.0 : x, y == 0 ? 0.0 : y, z == 0 ? 0.0 : z};  // -0 == +0
  for (int i = 0; i < 3; ++i) std::memcpy(&k.b[i], &v[i], 8);
  const auto [it, inserted] = index_of_.try_emplace(k, static_cast<int>(xyz_.size() / 3));
  if (inserted) xyz_.insert(xyz_.end(), {v[0], v[1], v[2]});
  return it->second;
}

}  // namespace zoo::detail
