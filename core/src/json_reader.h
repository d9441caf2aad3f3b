#pragma once
// Internal: reading JSON files with messages that name the file and the JSON pointer of the value at fault,
// expected vs found, e.g. "bear.zoo: /skeleton/joints/3/position: expected an array of 3 numbers, found "abc"".
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "zoo/error.h"
#include "zoo/mesh.h"

namespace zoo::detail {

/// A JSON pointer token for an object key ("~" -> "~0", "/" -> "~1").
std::string escape_pointer(const std::string& key);
/// A short form of a value for "found ..." (long objects / arrays summarised).
std::string found(const nlohmann::json& v);

/// Parses a whole file's text; ParseError "FILE:LINE: column C: not valid JSON: ..." (truncation noted).
nlohmann::json parse_json_file_text(const std::string& path, const std::string& text);

/// Validating accessors that name the JSON pointer of the value at fault (ParseError "FILE: /ptr: ...").
class JsonReader {
 public:
  using json = nlohmann::json;
  explicit JsonReader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& ptr, const std::string& what) const {
    throw ParseError(file_, 0, (ptr.empty() ? std::string("/") : ptr) + ": " + what);
  }
  const json& object(const json& v, const std::string& ptr, const char* what = "an object") const {
    if (!v.is_object()) fail(ptr, std::string("expected ") + what + ", found " + found(v));
    return v;
  }
  const json& array(const json& v, const std::string& ptr, const char* what = "an array") const {
    if (!v.is_array()) fail(ptr, std::string("expected ") + what + ", found " + found(v));
    return v;
  }
  const json& field(const json& obj, const std::string& ptr, const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(ptr, std::string("missing field \"") + key + "\"");
    return *it;
  }
  const json* optional(const json& obj, const char* key) const {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }
  double number(const json& v, const std::string& ptr, const char* what = "a number") const {
    if (!v.is_number()) fail(ptr, std::string("expected ") + what + ", found " + found(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(ptr, std::string("expected ") + what + ", found " + found(v));
    return x;
  }
  double positive(const json& v, const std::string& ptr) const {
    const double x = number(v, ptr, "a positive number");
    if (!(x > 0)) fail(ptr, "expected a positive number, found " + found(v));
    return x;
  }
  long long integer(const json& v, const std::string& ptr, long long lo, long long hi) const {
    const std::string what = "a whole number in " + std::to_string(lo) + ".." + std::to_string(hi);
    if (!v.is_number()) fail(ptr, "expected " + what + ", found " + found(v));
    const double x = v.get<double>();
    if (!(std::floor(x) == x) || x < static_cast<double>(lo) || x > static_cast<double>(hi))
      fail(ptr, "expected " + what + ", found " + found(v));
    return v.is_number_integer() ? v.get<long long>() : static_cast<long long>(x);
  }
  std::string string(const json& v, const std::string& ptr, const char* what = "a string") const {
    if (!v.is_string()) fail(ptr, std::string("expected ") + what + ", found " + found(v));
    return v.get<std::string>();
  }
  bool boolean(const json& v, const std::string& ptr) const {
    if (!v.is_boolean()) fail(ptr, "expected true or false, found " + found(v));
    return v.get<bool>();
  }
  Vec3 vec3(const json& v, const std::string& ptr) const {
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      fail(ptr, "expected an array of 3 numbers, found " + found(v));
    Vec3 p(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    if (!p.allFinite()) fail(ptr, "expected an array of 3 finite numbers, found " + found(v));
    return p;
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace zoo::detail
