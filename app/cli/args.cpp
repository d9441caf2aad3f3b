#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "command.h"
#include "zoo/error.h"

namespace zoo::cli {

Args::Args(const std::vector<std::string>& argv, const std::vector<std::string>& flags) {
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string name = a.substr(2), value;
      const auto eq = name.find('=');
      const bool is_flag = std::find(flags.begin(), flags.end(), name) != flags.end();
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      } else if (!is_flag) {
        if (i + 1 >= argv.size()) throw InvalidInput("option --" + name + " needs a value");
        value = argv[++i];
      }
      values_.emplace(name, value);
      order_.push_back(name);
    } else if (a == "-o") {
      if (i + 1 >= argv.size()) throw InvalidInput("option -o needs a value");
      values_.emplace("output", argv[++i]);
      order_.push_back("output");
    } else {
      positional_.push_back(a);
    }
  }
}

std::optional<std::string> Args::get(const std::string& name) const {
  auto range = values_.equal_range(name);
  if (range.first == range.second) return std::nullopt;
  return std::prev(range.second)->second;
}

std::vector<std::string> Args::all(const std::string& name) const {
  std::vector<std::string> out;
  auto range = values_.equal_range(name);
  for (auto it = range.first; it != range.second; ++it) out.push_back(it->second);
  return out;
}

std::string Args::get_or(const std::string& name, const std::string& fallback) const {
  auto v = get(name);
  return v ? *v : fallback;
}

double Args::number(const std::string& name, double fallback) const {
  auto v = get(name);
  if (!v) return fallback;
  try {
    size_t used = 0;
    const double x = std::stod(*v, &used);
    if (used != v->size() || !std::isfinite(x)) throw std::invalid_argument("");
    return x;
  } catch (const std::exception&) {
    throw InvalidInput("option --" + name + ": '" + *v + "' is not a finite number");
  }
}

int Args::integer(const std::string& name, int fallback, int min_value) const {
  auto v = get(name);
  if (!v) return fallback;
  try {
    size_t used = 0;
    const long x = std::stol(*v, &used);
    if (used != v->size()) throw std::invalid_argument("");
    if (x < min_value || x > 1000000000L)
      throw InvalidInput("option --" + name + ": " + *v + " is out of range (at least " + std::to_string(min_value) +
                         ")");
    return static_cast<int>(x);
  } catch (const InvalidInput&) {
    throw;
  } catch (const std::exception&) {
    throw InvalidInput("option --" + name + ": '" + *v + "' is not a whole number");
  }
}

void Args::allow_only(const std::vector<std::string>& known) const {
  for (const auto& name : order_)
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw InvalidInput(name == "output" ? "option -o is not known here"
                                          : "unknown option --" + name + " (see --help)");
}

void Args::expect_positionals(size_t n, const std::string& usage) const {
  if (positional_.size() != n)
    throw InvalidInput("expected " + std::to_string(n) + " argument(s), got " + std::to_string(positional_.size()) +
                       "; usage: " + usage);
}

SignedAxis parse_signed_axis(const std::string& option, const std::string& value) {
  std::string v = value;
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  SignedAxis a;
  if (!v.empty() && (v[0] == '+' || v[0] == '-')) a.sign = v[0] == '-' ? -1 : 1, v.erase(0, 1);
  if (v.size() == 1 && v[0] >= 'x' && v[0] <= 'z') {
    a.axis = v[0] - 'x';
    return a;
  }
  throw InvalidInput("option --" + option + ": '" + value + "' is not an axis (x, y, z, -x, +y, ...)");
}

UpAxis up_axis_of(const SignedAxis& a) {
  static constexpr UpAxis pos[3] = {UpAxis::X, UpAxis::Y, UpAxis::Z},
                          neg[3] = {UpAxis::NegX, UpAxis::NegY, UpAxis::NegZ};
  return (a.sign < 0 ? neg : pos)[a.axis];
}

bool print_progress(double fraction, const std::string& stage) {
  const int width = 30;
  const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * width));
  std::fprintf(stderr, "\r[%s%s] %3d%% %-30.30s", std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), static_cast<int>(std::lround(fraction * 100)), stage.c_str());
  if (fraction >= 1.0) std::fprintf(stderr, "\n");
  std::fflush(stderr);
  return true;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec)) return std::filesystem::equivalent(a, b, ec);
  return std::filesystem::absolute(a).lexically_normal() == std::filesystem::absolute(b).lexically_normal();
}

}  // namespace zoo::cli
