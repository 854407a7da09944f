// The options of a diagram's `solver:` section, as data: one table that the
// loader reads them by (engine/load/solver.cc), that `--set solver.NAME=...`
// goes through, and that `blockflow solvers` and docs/blocks.md print. An
// option is added here once, with its kind, unit, default, constraint and
// meaning, and every one of those places knows it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "blockflow/engine/constraint.h"
#include "blockflow/solvers/solver_config.h"

namespace blockflow {

struct SolverOption {
  enum class Kind {
    kChoice,   // one of `choices`
    kNumber,   // a number in `unit`, admitted by `rule`
  };
  std::string name;
  Kind kind = Kind::kNumber;
  std::string unit;                  // "" dimensionless, "s", "any" (a value's unit)
  std::vector<std::string> choices;  // kChoice
  ValueRule rule;                    // kNumber
  std::string applies_to;            // "all", "cvode" or "ode4"
  std::string doc;
  // The option's value in a config, as text ("bdf", "1e-06"): the default
  // is what it gives for SolverConfig{}.
  std::function<std::string(const SolverConfig&)> get;
  // Sets a choice (one of `choices`) or a number (admitted by `rule`).
  std::function<void(SolverConfig&, const std::string&)> set_choice;
  std::function<void(SolverConfig&, double)> set_number;
};

// A solver by its `type` name, for `blockflow solvers` and the docs.
struct SolverDescription {
  std::string name;     // "ode45"
  std::string step;     // "variable" or "fixed"
  std::string kind;     // "explicit" or "implicit"
  std::string method;   // "Dormand-Prince 5(4)"
  std::string library;  // "ARKODE ERKStep", "CVODE", "blockflow"
};
const std::vector<SolverDescription>& SolverDescriptions();

// Every option, in the order the docs list them.
const std::vector<SolverOption>& SolverOptions();
// The option of that name, or nullptr.
const SolverOption* FindSolverOption(const std::string& name);
// Their names, for messages.
std::vector<std::string> SolverOptionNames();

}  // namespace blockflow
