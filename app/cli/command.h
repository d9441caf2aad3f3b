#pragma once
// zooworld-cli subcommands. Each lives in its own cmd_NAME.cpp and registers itself with ZOO_COMMAND.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "zoo/mesh.h"

namespace zoo::cli {

/// Parsed command line of one subcommand: positionals and `--name value` / `--name=value` / `--flag`.
class Args {
 public:
  /// `flags` lists options that take no value (e.g. "stats", "progress"); all other options take one.
  Args(const std::vector<std::string>& argv, const std::vector<std::string>& flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  /// Last value of an option, if given.
  std::optional<std::string> get(const std::string& name) const;
  /// Every value of a repeatable option, in order.
  std::vector<std::string> all(const std::string& name) const;
  std::string get_or(const std::string& name, const std::string& fallback) const;
  /// Numeric option; throws zoo::InvalidInput naming the option if the value is not a number / in range.
  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback, int min_value = 0) const;
  /// Throws InvalidInput naming any option not in `known` (flags included).
  void allow_only(const std::vector<std::string>& known) const;
  /// Exactly `n` positionals, else InvalidInput with `usage`.
  void expect_positionals(size_t n, const std::string& usage) const;

 private:
  std::vector<std::string> positional_;
  std::multimap<std::string, std::string> values_;
  std::vector<std::string> order_;
};

struct Command {
  std::string name;
  std::string summary;                                           ///< one line, shown by `zooworld-cli --help`
  std::string help;                                              ///< full text, shown by `zooworld-cli NAME --help`
  std::function<int(const std::vector<std::string>& argv)> run;  ///< argv excludes the command name
};

std::map<std::string, Command>& registry();

struct Registrar {
  explicit Registrar(Command c) { registry()[c.name] = std::move(c); }
};

#define ZOO_CLI_CONCAT2(a, b) a##b
#define ZOO_CLI_CONCAT(a, b) ZOO_CLI_CONCAT2(a, b)
#define ZOO_COMMAND(...)                                                      \
  static ::zoo::cli::Registrar ZOO_CLI_CONCAT(zoo_cli_registrar_, __LINE__) { \
    ::zoo::cli::Command { __VA_ARGS__ }                                       \
  }

/// True if a and b name the same file (existing or not).
bool same_file(const std::string& a, const std::string& b);

/// A signed axis: `axis` 0, 1, 2 for x, y, z and `sign` +1 or -1.
struct SignedAxis {
  int axis = 1;
  int sign = 1;
};

/// "x", "+y", "-z" (any case) → the signed axis; InvalidInput naming the option otherwise (--up, --forward).
SignedAxis parse_signed_axis(const std::string& option, const std::string& value);
/// The project's up axis of a signed axis.
UpAxis up_axis_of(const SignedAxis& a);

/// Prints a progress bar on stderr ("\r[#####     ] 50% stage"), used by --progress.
bool print_progress(double fraction, const std::string& stage);

}  // namespace zoo::cli
