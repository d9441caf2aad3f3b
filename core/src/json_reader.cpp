#include "json_reader.h"

#include "text_file_util.h"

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

/// 1-based line and column of byte `at` of `text`.
std::pair<int, int> line_and_column(const std::string& text, size_t at) {
  int line = 1, col = 1;
  for (size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

/// nlohmann's parse error -> "FILE:LINE: column C: not valid JSON: ...".
[[noreturn]] void throw_json_syntax(const std::string& path, const std::string& text, const json::parse_error& e) {
  const size_t byte = e.byte == 0 ? 0 : e.byte - 1;  // e.byte is 1-based
  const auto [line, col] = line_and_column(text, byte);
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

/// "FILE:LINE: column C: WHAT" for byte `at` of `text`.
[[noreturn]] void throw_at(const std::string& path, const std::string& text, size_t at, const std::string& what) {
  const auto [line, col] = line_and_column(text, at);
  throw ParseError(path, line, "column " + std::to_string(col) + ": " + what);
}

/// One linear pass before parsing: nesting deeper than kMaxJsonDepth or a string longer than kMaxJsonString is
/// refused with its line, so that no later recursion over the value (copies, comparisons, dumps) can overflow
/// the stack and no message or name can be megabytes long.
void check_json_bounds(const std::string& path, const std::string& text) {
  int depth = 0;
  bool in_string = false;
  size_t string_start = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      if (in_string && i - string_start > kMaxJsonString)
        throw_at(path, text, string_start, "a string longer than " + std::to_string(kMaxJsonString) + " bytes");
      continue;
    }
    if (c == '"') {
      in_string = true;
      string_start = i;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw_at(path, text, i, "JSON nested more than " + std::to_string(kMaxJsonDepth) + " levels deep");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

json parse_json_file_text(const std::string& path, const std::string& text) {
  check_json_bounds(path, text);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw_json_syntax(path, text, e);
  } catch (const json::out_of_range& e) {
    // A number beyond a double (1e999): nlohmann names the token; find it for the line.
    std::string what = e.what();
    const size_t q = what.find("parsing '");
    const std::string token =
        q == std::string::npos ? std::string() : what.substr(q + 9, what.find('\'', q + 9) - q - 9);
    const size_t at = token.empty() ? std::string::npos : text.find(token);
    const std::string msg = "the number " + (token.empty() ? std::string() : "'" + shown(token) + "' ") +
                            "is beyond the range of a double (not a finite number)";
    if (at == std::string::npos) throw ParseError(path, 0, msg);
    throw_at(path, text, at, msg);
  } catch (const json::exception& e) {
    throw ParseError(path, 0, "not valid JSON: " + shown(e.what(), 200));
  }
}

}  // namespace zoo::detail
