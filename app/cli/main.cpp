// zooworld-cli: the headless front end of the ZooWorld core.
#include <cstdio>
#include <exception>
#include <iostream>

#include "command.h"
#include "zoo/error.h"
#include "zoo/version.h"

namespace zoo::cli {

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> r;
  return r;
}

}  // namespace zoo::cli

namespace {
void print_usage() {
  std::cout << "usage: zooworld-cli COMMAND [ARGS] [--help]\n\n"
               "Skeleton-based ARAP posing of animal meshes, headless.\n\ncommands:\n";
  for (const auto& [name, c] : zoo::cli::registry()) {
    std::printf("  %-10s %s\n", name.c_str(), c.summary.c_str());
  }
  std::cout << "\n`zooworld-cli COMMAND --help` describes one command.\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "zooworld-cli " ZOO_VERSION_STRING "\n";
    return 0;
  }
  auto& reg = zoo::cli::registry();
  auto it = reg.find(args[0]);
  if (it == reg.end()) {
    std::cerr << "zooworld-cli: unknown command '" << args[0] << "' (see zooworld-cli --help)\n";
    return 2;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  for (const auto& a : rest)
    if (a == "--help" || a == "-h") {
      std::cout << it->second.help;
      return 0;
    }
  try {
    return it->second.run(rest);
  } catch (const zoo::Cancelled&) {
    std::cerr << "zooworld-cli " << args[0] << ": cancelled\n";
    return 130;
  } catch (const zoo::Error& e) {
    std::cerr << "zooworld-cli " << args[0] << ": error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "zooworld-cli " << args[0] << ": internal error: " << e.what() << "\n";
    return 3;
  }
}
