#include "zoo/skeleton_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "text_file_util.h"
#include "zoo/error.h"

namespace zoo {
namespace {

// ---------------------------------------------------------------------------------------------------------
// Small text helpers (locale-independent: the editor's Qt application sets the C locale from the
// environment, which would make strtod read "0,5" in some locales).

std::string read_whole_file(const std::string& path) { return detail::read_text_file(path, "skeleton file"); }

struct TextLine {
  int number = 0;                   // 1-based line number in the file
  std::vector<std::string> tokens;  // blank-separated tokens
  std::string joined;               // the tokens joined by single spaces
  std::vector<size_t> offset;       // where each token starts in `joined`
};

// At most this many blank-separated fields on a line: a joint line has 5 plus the words of two names. The
// bound keeps the split rule's work (quadratic in a line's fields) small on hostile input.
constexpr size_t kMaxFieldsPerLine = 256;

// Splits into lines (LF or CRLF), drops a UTF-8 BOM, blank lines and '#' comment lines.
std::vector<TextLine> content_lines(const std::string& text, const std::string& file) {
  std::vector<TextLine> out;
  size_t pos = 0;
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) pos = 3;
  int number = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++number;
    TextLine line;
    line.number = number;
    size_t i = pos;
    while (i < end) {
      while (i < end && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      size_t j = i;
      while (j < end && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j > i) {
        if (line.tokens.size() == kMaxFieldsPerLine && line.tokens[0][0] != '#')
          throw ParseError(file, number,
                           "more than " + std::to_string(kMaxFieldsPerLine) +
                               " fields on one line (a joint line is 'index name x y z [parent name]')");
        line.offset.push_back(line.joined.size() + (line.joined.empty() ? 0 : 1));
        if (!line.joined.empty()) line.joined += ' ';
        line.joined.append(text, i, j - i);
        line.tokens.emplace_back(text.substr(i, j - i));
      }
      i = j;
    }
    if (!line.tokens.empty() && line.tokens[0][0] != '#') out.push_back(std::move(line));
    if (end == text.size()) break;
    pos = end + 1;
  }
  return out;
}

// A token that reads completely as a double (from_chars: "nan", "inf" included; a leading '+' allowed).
// Out-of-range values (1e999) read as ±inf so that they are reported as non-finite.
bool parse_number(const std::string& tok, double& value) {
  const char* b = tok.data();
  const char* e = tok.data() + tok.size();
  bool negative = false;
  if (b != e && *b == '+')
    ++b;
  else if (b != e && *b == '-') {
    negative = true;
    ++b;
  }
  if (b == e || *b == '+' || *b == '-') return false;
  double v = 0;
  auto [ptr, ec] = std::from_chars(b, e, v);
  if (ptr != e) return false;
  if (ec == std::errc::result_out_of_range) {
    // Distinguish overflow from underflow by the exponent's sign: tiny values become 0.
    const bool underflow = tok.find("e-") != std::string::npos || tok.find("E-") != std::string::npos;
    v = underflow ? 0.0 : HUGE_VAL;
  } else if (ec != std::errc()) {
    return false;
  }
  value = negative ? -v : v;
  return true;
}

bool parse_integer(const std::string& tok, long long& value) {
  const char* b = tok.data();
  const char* e = tok.data() + tok.size();
  if (b != e && *b == '+') {
    ++b;
    if (b != e && *b == '-') return false;
  }
  if (b == e) return false;
  auto [ptr, ec] = std::from_chars(b, e, value);
  return ec == std::errc() && ptr == e;
}

bool is_number(const std::string& tok) {
  double v;
  return parse_number(tok, v);
}

std::string line_text(const TextLine& l) { return detail::shown(l.joined, 80); }

std::string shortest(double x) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, ptr);
}

// ---------------------------------------------------------------------------------------------------------
// Common validation: a parsed joint with its line, before a Skeleton exists.

struct RawJoint {
  int line = 0;
  long long index = 0;
  std::string name;
  Vec3 position = Vec3::Zero();
  int parent = -1;  // position in the RawJoint vector, -1: root
};

// Checks roots and cycles with line numbers, orders by file index and builds the Skeleton.
Skeleton finish(std::vector<RawJoint> raw, const std::string& file) {
  if (raw.empty()) throw ParseError(file, 0, "no joints (empty skeleton file)");
  const int n = static_cast<int>(raw.size());
  int root = -1;
  for (int k = 0; k < n; ++k) {
    if (raw[k].parent == k)
      throw ParseError(file, raw[k].line, "joint '" + detail::shown(raw[k].name) + "' is its own parent");
    if (raw[k].parent != -1) continue;
    if (root != -1)
      throw ParseError(file, raw[k].line,
                       "joint '" + detail::shown(raw[k].name) + "' has no parent, but joint '" +
                           detail::shown(raw[root].name) + "' (line " + std::to_string(raw[root].line) +
                           ") is already the root; exactly one root is allowed");
    root = k;
  }
  // Cycle detection: colour 0 unvisited, 1 on the current walk, 2 known to reach the root.
  std::vector<int> colour(n, 0);
  for (int s = 0; s < n; ++s) {
    if (colour[s]) continue;
    std::vector<int> walk;
    int k = s;
    while (k != -1 && colour[k] == 0) {
      colour[k] = 1;
      walk.push_back(k);
      k = raw[k].parent;
    }
    if (k != -1 && colour[k] == 1) {
      // k is on a cycle: list it starting from its member that comes first in the file.
      std::vector<int> cyc;
      int c = k;
      do {
        cyc.push_back(c);
        c = raw[c].parent;
      } while (c != k);
      const auto first =
          std::min_element(cyc.begin(), cyc.end(), [&](int a, int b) { return raw[a].line < raw[b].line; });
      std::rotate(cyc.begin(), first, cyc.end());
      std::string chain;
      constexpr size_t kListed = 8;  // a long cycle is cut in the message
      for (size_t m = 0; m < std::min(cyc.size(), kListed); ++m)
        chain += "'" + detail::shown(raw[cyc[m]].name) + "' -> ";
      if (cyc.size() > kListed) chain += "... (" + std::to_string(cyc.size()) + " joints) -> ";
      chain += "'" + detail::shown(raw[cyc[0]].name) + "'";
      // The file lists a joint's parent on the joint's line, so name it as "child -> parent".
      throw ParseError(file, raw[cyc[0]].line,
                       std::string(root == -1 ? "no root joint (every joint has a parent): " : "") + "joint '" +
                           detail::shown(raw[cyc[0]].name) + "' is on a parent cycle " + chain +
                           " (each joint -> its parent)");
    }
    for (int m : walk) colour[m] = 2;
  }
  if (root == -1) throw ParseError(file, 0, "no root joint");  // unreachable: no root implies a cycle

  // Ascending file index.
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return raw[a].index < raw[b].index; });
  std::vector<int> new_pos(n);
  for (int k = 0; k < n; ++k) new_pos[order[k]] = k;
  std::vector<Joint> joints(n);
  for (int k = 0; k < n; ++k) {
    const RawJoint& r = raw[order[k]];
    joints[k].name = r.name;
    joints[k].position = r.position;
    joints[k].parent = r.parent < 0 ? -1 : new_pos[r.parent];
  }
  try {
    return Skeleton(std::move(joints));
  } catch (const InvalidInput& e) {  // safety net: everything above should have caught it with a line
    throw ParseError(file, 0, e.what());
  }
}

void check_index(const TextLine& l, const std::string& file, long long& index) {
  const std::string& t = l.tokens[0];
  if (!parse_integer(t, index)) {
    if (is_number(t)) throw ParseError(file, l.number, "joint index '" + detail::shown(t) + "' is not a whole number");
    throw ParseError(file, l.number,
                     "garbage: expected a joint line 'index name x y z [parent name]', found '" + line_text(l) + "'");
  }
  if (index < 0 || index > INT_MAX)
    throw ParseError(file, l.number,
                     "joint index " + detail::shown(t) + " is out of range (0 .. " + std::to_string(INT_MAX) + ")");
}

void check_finite(const TextLine& l, const std::string& file, const std::string& who, size_t first, Vec3& p) {
  static const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    double v = 0;
    parse_number(l.tokens[first + a], v);
    if (!std::isfinite(v))
      throw ParseError(file, l.number,
                       "non-finite " + std::string(axis[a]) + " coordinate '" + detail::shown(l.tokens[first + a]) +
                           "' of joint " + who);
    p[a] = v;
  }
}

bool is_header(const TextLine& l) {
  long long dummy;
  if (parse_integer(l.tokens[0], dummy)) return false;
  auto lower = [](std::string s) {
    for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  for (size_t i = 0; i + 2 < l.tokens.size(); ++i)
    if (lower(l.tokens[i]) == "x" && lower(l.tokens[i + 1]) == "y" && lower(l.tokens[i + 2]) == "z") return true;
  return false;
}

void write_atomic(const std::string& path, const std::string& content) {
  detail::write_text_file_atomically(path, content);
}

}  // namespace

// -----------------------------------------------------------------------------------------------------------

SkeletonFormat detect_skeleton_format(const std::string& text) {
  std::vector<TextLine> lines;
  try {
    lines = content_lines(text, "");
  } catch (const ParseError&) {
    return SkeletonFormat::Text;  // the text reader reports the line
  }
  if (lines.empty()) return SkeletonFormat::Text;
  // Integer-shaped, not necessarily in range: a Pinocchio file with a huge parent index is still Pinocchio's
  // (and reported as a bad parent index), not a text file whose joint names are numbers.
  auto integer_shaped = [](const std::string& t) {
    const size_t b = !t.empty() && (t[0] == '-' || t[0] == '+') ? 1 : 0;
    return t.size() > b && std::all_of(t.begin() + static_cast<std::ptrdiff_t>(b), t.end(),
                                       [](char c) { return c >= '0' && c <= '9'; });
  };
  for (const auto& l : lines) {
    if (l.tokens.size() != 5 || !integer_shaped(l.tokens[0]) || !integer_shaped(l.tokens[4]) ||
        !is_number(l.tokens[1]) || !is_number(l.tokens[2]) || !is_number(l.tokens[3]))
      return SkeletonFormat::Text;
  }
  return SkeletonFormat::Pinocchio;
}

Skeleton read_skeleton(const std::string& path) {
  const std::string text = read_whole_file(path);
  return detect_skeleton_format(text) == SkeletonFormat::Pinocchio ? parse_pinocchio_skeleton(text, path)
                                                                   : parse_skeleton_text(text, path);
}

Skeleton read_skeleton_text(const std::string& path) { return parse_skeleton_text(read_whole_file(path), path); }

Skeleton read_pinocchio_skeleton(const std::string& path) {
  return parse_pinocchio_skeleton(read_whole_file(path), path);
}

Skeleton parse_skeleton_text(const std::string& text, const std::string& file) {
  auto lines = content_lines(text, file);
  if (!lines.empty() && is_header(lines.front())) lines.erase(lines.begin());
  if (lines.empty()) throw ParseError(file, 0, "no joints (empty skeleton file)");

  struct Rec {
    const TextLine* line;
    long long index;
    std::vector<size_t> splits;  // candidate positions of the first coordinate, ascending
  };
  std::vector<Rec> recs;
  recs.reserve(lines.size());
  for (const auto& l : lines) {
    Rec r{&l, 0, {}};
    check_index(l, file, r.index);
    if (l.tokens.size() < 5)
      throw ParseError(file, l.number,
                       "missing fields: expected 'index name x y z [parent name]', found '" + line_text(l) + "'");
    for (size_t i = 2; i + 2 < l.tokens.size(); ++i)
      if (is_number(l.tokens[i]) && is_number(l.tokens[i + 1]) && is_number(l.tokens[i + 2])) r.splits.push_back(i);
    if (r.splits.empty()) {
      // Name the first token after the name that is not a number, for a precise message.
      throw ParseError(file, l.number,
                       "missing or non-numeric coordinates: expected 'index name x y z [parent name]' "
                       "with three numbers after the name, found '" +
                           line_text(l) + "'");
    }
    recs.push_back(std::move(r));
  }

  // Rule c: narrow ambiguous lines to splits whose parent part is empty or a possible name of another line.
  // Names and parents are views into the line's joined tokens: no copy per candidate split.
  auto name_of = [](const Rec& r, size_t i) {
    const TextLine& l = *r.line;
    return std::string_view(l.joined).substr(l.offset[1], l.offset[i] - 1 - l.offset[1]);
  };
  auto parent_of = [](const Rec& r, size_t i) {
    const TextLine& l = *r.line;
    return i + 3 < l.tokens.size() ? std::string_view(l.joined).substr(l.offset[i + 3]) : std::string_view();
  };
  bool changed = true;
  while (changed) {
    changed = false;
    std::multimap<std::string_view, size_t> possible;  // name -> line (rec index)
    for (size_t k = 0; k < recs.size(); ++k)
      for (size_t i : recs[k].splits) possible.emplace(name_of(recs[k], i), k);
    for (size_t k = 0; k < recs.size(); ++k) {
      Rec& r = recs[k];
      if (r.splits.size() < 2) continue;
      std::vector<size_t> keep;
      for (size_t i : r.splits) {
        const std::string_view p = parent_of(r, i);
        bool ok = p.empty();
        auto range = possible.equal_range(p);
        for (auto it = range.first; !ok && it != range.second; ++it) ok = it->second != k;
        if (ok) keep.push_back(i);
      }
      if (!keep.empty() && keep.size() < r.splits.size()) {
        r.splits = std::move(keep);
        changed = true;
      }
    }
  }

  // Rule d: a split with a parent beats the root split, then the rightmost remaining split wins.
  for (Rec& r : recs) {
    if (r.splits.size() < 2) continue;
    std::vector<size_t> with_parent;
    for (size_t i : r.splits)
      if (!parent_of(r, i).empty()) with_parent.push_back(i);
    if (!with_parent.empty()) r.splits = std::move(with_parent);
  }
  // Duplicate checks with line numbers.
  std::vector<RawJoint> raw;
  raw.reserve(recs.size());
  std::vector<std::string> parent_names;
  std::unordered_map<long long, int> line_of_index;
  std::unordered_map<std::string, int> pos_of_name;
  for (const Rec& r : recs) {
    const TextLine& l = *r.line;
    const size_t i = r.splits.back();
    RawJoint j;
    j.line = l.number;
    j.index = r.index;
    j.name = std::string(name_of(r, i));
    check_finite(l, file, "'" + detail::shown(j.name) + "'", i, j.position);
    if (auto [it, fresh] = line_of_index.emplace(r.index, l.number); !fresh)
      throw ParseError(file, l.number,
                       "joint index " + std::to_string(r.index) + " is used twice (also on line " +
                           std::to_string(it->second) + ")");
    if (auto [it, fresh] = pos_of_name.emplace(j.name, static_cast<int>(raw.size())); !fresh)
      throw ParseError(file, l.number,
                       "joint name '" + detail::shown(j.name) + "' is used twice (also on line " +
                           std::to_string(raw[it->second].line) + ")");
    parent_names.emplace_back(parent_of(r, i));
    raw.push_back(std::move(j));
  }
  for (size_t k = 0; k < raw.size(); ++k) {
    const std::string& p = parent_names[k];
    if (p.empty()) continue;
    auto it = pos_of_name.find(p);
    if (it == pos_of_name.end())
      throw ParseError(
          file, raw[k].line,
          "parent '" + detail::shown(p) + "' of joint '" + detail::shown(raw[k].name) + "' is not defined");
    raw[k].parent = it->second;
  }
  return finish(std::move(raw), file);
}

Skeleton parse_pinocchio_skeleton(const std::string& text, const std::string& file) {
  const auto lines = content_lines(text, file);
  if (lines.empty()) throw ParseError(file, 0, "no joints (empty skeleton file)");
  std::vector<RawJoint> raw;
  std::vector<long long> parent_index;
  std::unordered_map<long long, int> pos_of_index;
  for (const auto& l : lines) {
    RawJoint j;
    j.line = l.number;
    long long idx = 0;
    if (!parse_integer(l.tokens[0], idx) || idx < 0 || idx > INT_MAX) {
      if (!is_number(l.tokens[0]))
        throw ParseError(file, l.number, "garbage: expected 'index x y z parentIndex', found '" + line_text(l) + "'");
      throw ParseError(file, l.number,
                       "joint index '" + detail::shown(l.tokens[0]) + "' is not a non-negative whole number");
    }
    if (l.tokens.size() != 5)
      throw ParseError(file, l.number,
                       std::string(l.tokens.size() < 5 ? "missing fields" : "too many fields") +
                           ": expected 'index x y z parentIndex' (5 fields), found " + std::to_string(l.tokens.size()) +
                           " in '" + line_text(l) + "'");
    for (int a = 1; a <= 3; ++a)
      if (!is_number(l.tokens[a]))
        throw ParseError(
            file, l.number,
            "coordinate '" + detail::shown(l.tokens[a]) + "' of joint " + std::to_string(idx) + " is not a number");
    j.index = idx;
    j.name = "joint" + std::to_string(idx);
    check_finite(l, file, std::to_string(idx), 1, j.position);
    long long p = 0;
    if (!parse_integer(l.tokens[4], p) || p < -1)
      throw ParseError(file, l.number,
                       "parent index '" + detail::shown(l.tokens[4]) + "' of joint " + std::to_string(idx) +
                           " is not a joint index or -1");
    if (auto [it, fresh] = pos_of_index.emplace(idx, static_cast<int>(raw.size())); !fresh)
      throw ParseError(file, l.number,
                       "joint index " + std::to_string(idx) + " is used twice (also on line " +
                           std::to_string(raw[it->second].line) + ")");
    parent_index.push_back(p);
    raw.push_back(std::move(j));
  }
  for (size_t k = 0; k < raw.size(); ++k) {
    const long long p = parent_index[k];
    if (p == -1) continue;
    auto it = pos_of_index.find(p);
    if (it == pos_of_index.end())
      throw ParseError(
          file, raw[k].line,
          "parent index " + std::to_string(p) + " of joint " + std::to_string(raw[k].index) + " is not defined");
    raw[k].parent = it->second;
  }
  return finish(std::move(raw), file);
}

std::string format_skeleton_text(const Skeleton& s) {
  for (const Joint& j : s.joints()) {
    const std::string& n = j.name;
    const bool bad_char = n.find_first_of(std::string("\n\r\t\v\f\0", 6)) != std::string::npos;
    if (n.empty() || bad_char || n.front() == ' ' || n.back() == ' ' || n.find("  ") != std::string::npos)
      throw InvalidInput("skeleton: joint name '" + n +
                         "' cannot be written to the text format (empty, a line break or tab, or "
                         "leading/trailing/double spaces)");
  }
  std::string out = "node_name x y z previous_node_name\n";
  for (int k = 0; k < s.joint_count(); ++k) {
    const Joint& j = s.joint(k);
    out += std::to_string(k) + " " + j.name + " " + shortest(j.position.x()) + " " + shortest(j.position.y()) + " " +
           shortest(j.position.z());
    if (j.parent >= 0) out += " " + s.joint(j.parent).name;
    out += "\n";
  }
  // The split rule must read this back to the same skeleton (names with numeric tokens could confuse it).
  Skeleton back;
  try {
    back = parse_skeleton_text(out, "<written skeleton>");
  } catch (const Error& e) {
    throw InvalidInput(std::string("skeleton: its joint names cannot be written unambiguously: ") + e.what());
  }
  for (int k = 0; k < s.joint_count(); ++k) {
    const Joint& a = s.joint(k);
    const Joint& b = back.joint(k);
    if (a.name != b.name || a.parent != b.parent || a.position != b.position)
      throw InvalidInput("skeleton: joint name '" + detail::shown(a.name) +
                         "' cannot be written unambiguously (its numeric tokens read back as coordinates)");
  }
  return out;
}

void write_skeleton(const std::string& path, const Skeleton& skeleton) {
  write_atomic(path, format_skeleton_text(skeleton));
}

void write_pinocchio_skeleton(const std::string& path, const Skeleton& s) {
  std::string out;
  for (int k = 0; k < s.joint_count(); ++k) {
    const Joint& j = s.joint(k);
    out += std::to_string(k) + " " + shortest(j.position.x()) + " " + shortest(j.position.y()) + " " +
           shortest(j.position.z()) + " " + std::to_string(j.parent) + "\n";
  }
  write_atomic(path, out);
}

}  // namespace zoo
