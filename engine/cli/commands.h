// The subcommands of the blockflow program. Each returns its exit code:
// 0 success, 1 simulation failure, 2 bad input (InputError is thrown).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "engine/loader.h"
#include "engine/registry.h"

namespace blockflow {

struct RunArgs {
  std::string diagram;
  LoadOptions load;
  std::optional<double> t_end;
  std::string out;
  bool quiet = false;
};

int RunCommand(RunArgs args, const BlockRegistry& registry);
int CheckCommand(const std::string& diagram, const LoadOptions& load, const BlockRegistry& registry);
int BlocksCommand(const std::string& type, const BlockRegistry& registry, std::ostream& os);

}  // namespace blockflow
