#pragma once
// zooworld-cli weights PROJECT with tool options (--normalize, --limit, --clean, --smooth, --mirror,
// --recompute, --lock): the weight tools of zoo/weight_tools.h on a project's weights.
#include "command.h"

namespace zoo::cli {

/// True when any weight tool option is given.
bool has_weight_tools(const Args& args);
/// The option names the tools take (for Args::allow_only).
const std::vector<std::string>& weight_tool_options();
/// Runs the given tools in the order recompute, smooth, mirror, clean, limit, normalise on the project's
/// weights and saves the project (the weights become "imported": edited by hand). Returns the exit status.
int run_weight_tools(const Args& args, const std::string& project_path);

}  // namespace zoo::cli
