// What a run is asked for: its end time, how often it logs, and its
// continuous solver (from a diagram's t_end, log_dt and solver: sections;
// docs/format.md). A header of its own, so that what reads options (the
// loader) does not depend on what runs them (the simulator).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "blockflow/engine/diagram.h"
#include "blockflow/solvers/solver_config.h"

namespace blockflow {

struct SimulationOptions {
  double t_end = 10.0;
  double log_dt = 0.0;  // 0: log at every major step
  SolverConfig solver;
  // Run the schedule compiled (docs/compiled.md): the same results, from a
  // library compiled once per diagram structure; the interpreter when it
  // cannot be had.
  bool compiled = false;
  // The interpreter's batched calls (engine/rhs_batch.h); false calls every
  // block's Calc methods instead, with the same results (for comparing).
  bool batched_calls = true;
  // Parameters ("block" flat id, parameter name) that a compiled schedule
  // reads at run time rather than inlines, besides those the run's context
  // has had set (Context::parameter_tunable): what `--set` names.
  std::vector<std::pair<std::string, std::string>> tunable_parameters;

  void Validate() const;  // throws std::invalid_argument
};

// The most major steps a run may make (every rate's hits, and the logging
// times, counted to t_end): a period or a log_dt that would make more is
// refused before the run, with the number it would make.
constexpr double kMaxMajorSteps = 1e9;
// A period (or log_dt) must be at least this fraction of max(1 s, t_end)
// (a hundred times the tolerance, 1e-12 of it, within which two hits are
// one step).
constexpr double kMinPeriodFraction = 1e-10;

// A reason a diagram cannot be run with some options, found before the
// run: at block `block` (its rate), or in the options (block -1).
struct SimulationProblem {
  enum class Setting { kRate, kLogDt, kSolver };  // what is to blame
  Setting setting = Setting::kRate;
  int block = -1;  // kRate: a block of that rate
  std::string message;
};

// Every such problem: a period or log_dt below kMinPeriodFraction, more
// than kMaxMajorSteps major steps, a CVODE Newton matrix larger than
// kMaxDenseMatrixBytes. The loader reports them as bad input; the
// Simulator refuses to run with any.
std::vector<SimulationProblem> CheckSimulation(const Diagram& diagram, const SimulationOptions& options);


}  // namespace blockflow
