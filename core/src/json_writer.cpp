#include "json_writer.h"

namespace zoo::detail {

namespace {

using ojson = nlohmann::ordered_json;

bool is_flat(const ojson& j, int depth) {
  if (j.is_primitive()) return true;
  if (depth == 0) return false;
  for (const auto& e : j) {
    if (!is_flat(e, depth - 1)) return false;
  }
  return true;
}

std::string inline_form(const ojson& j) {
  if (j.is_primitive()) return j.dump();
  std::string s;
  if (j.is_array()) {
    s = "[";
    bool first = true;
    for (const auto& e : j) {
      if (!first) s += ", ";
      first = false;
      s += inline_form(e);
    }
    return s + "]";
  }
  s = "{";
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!first) s += ", ";
    first = false;
    s += ojson(it.key()).dump() + ": " + inline_form(it.value());
  }
  return s + "}";
}

void pretty(const ojson& j, std::string& out, int indent) {
  if (j.is_primitive() || j.empty()) {
    out += j.is_primitive() ? j.dump() : (j.is_array() ? "[]" : "{}");
    return;
  }
  if (is_flat(j, 2)) {
    std::string s = inline_form(j);
    if (s.size() + static_cast<size_t>(indent) <= 110) {
      out += s;
      return;
    }
  }
  const std::string pad(static_cast<size_t>(indent) + 2, ' ');
  out += j.is_array() ? "[\n" : "{\n";
  bool first = true;
  if (j.is_array()) {
    for (const auto& e : j) {
      if (!first) out += ",\n";
      first = false;
      out += pad;
      pretty(e, out, indent + 2);
    }
  } else {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out += pad + ojson(it.key()).dump() + ": ";
      pretty(it.value(), out, indent + 2);
    }
  }
  out += "\n" + std::string(static_cast<size_t>(indent), ' ') + (j.is_array() ? "]" : "}");
}

}  // namespace

std::string pretty_json(const ojson& j) {
  std::string out;
  pretty(j, out, 0);
  return out;
}

ojson vec3_json(const Vec3& v) { return ojson::array({v.x(), v.y(), v.z()}); }

}  // namespace zoo::detail
