// Internal to the loader: a diagram's `solver:` section, read by the table
// of solver options (solvers/solver_options.h).
#pragma once

#include "blockflow/engine/load/raw.h"
#include "blockflow/engine/load/expression.h"
#include "blockflow/engine/simulation_options.h"

namespace blockflow::loader_internal {

// Reads `solver: {type: ..., rtol: ...}` into options.solver; every
// problem (an unknown option, a value of the wrong kind or out of its
// range) goes to `errors`, citing the option.
void ParseSolver(const RawEntry& e, SimulationOptions& options, const Scope& scope, DiagnosticList& errors);
// One option (`rtol: 1e-8`, or `--set solver.rtol=1e-8`).
void ParseSolverOption(const RawEntry& p, SimulationOptions& options, const Scope& scope, DiagnosticList& errors);

}  // namespace blockflow::loader_internal
