#include "json_reader.h"

namespace zoo::detail {

using json = nlohmann::json;

std::string escape_pointer(const std::string& key) {
  std::string s;
  for (char c : key) {
    if (c == '~')
      s += "~0";
    else if (c == '/')
      s += "~1";
    else
      s += c;
  }
  return s;
}

std::string found(const json& v) {
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (v.is_object() && s.size() > 40) return "an object";
  if (v.is_array() && s.size() > 40) return "an array of " + std::to_string(v.size());
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

namespace {

/// nlohmann's parse error -> "FILE:LINE: column C: not valid JSON: ...".
[[noreturn]] void throw_json_syntax(const std::string& path, const std::string& text, const json::parse_error& e) {
  const size_t byte = e.byte == 0 ? 0 : e.byte - 1;  // e.byte is 1-based
  int line = 1, col = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  std::string what = e.what();
  const auto at = what.find("column ");
  if (at != std::string::npos) {
    const auto colon = what.find(": ", at);
    if (colon != std::string::npos) what = what.substr(colon + 2);
  }
  std::string msg = "column " + std::to_string(col) + ": not valid JSON: " + what;
  if (e.byte >= text.size()) msg += " (the file ends early: truncated?)";
  throw ParseError(path, line, msg);
}

}  // namespace

json parse_json_file_text(const std::string& path, const std::string& text) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw_json_syntax(path, text, e);
  }
}

}  // namespace zoo::detail
