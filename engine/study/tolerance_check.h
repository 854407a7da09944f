// `blockflow run --check-tolerance`: is the result of a run a result of
// its solver's tolerance? The diagram runs again with every tolerance
// divided by 10 (rtol, atol; the step h of a fixed-step solver), and the
// logged signals of the two runs are compared at every logged time.
// A difference well above what the tolerance asks (docs/solvers.md) means
// the first run was too loose: a sliding-mode sign that flips, a crossing
// taken on the other side.
#pragma once

#include <string>

#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"

namespace blockflow {

struct ToleranceReport {
  SolverConfig tighter;    // what the second run used
  double largest = 0.0;    // the largest |difference| of a logged value
  std::string column;      // where it is ("" when nothing is logged)
  double time = 0.0;       // and when
  double scale = 0.0;      // that column's largest |value| in the first run
  // largest / max(scale, atol): what the relative tolerance should bound.
  double relative = 0.0;
  // True when `relative` is above 100 rtol (above 1e-3 for a fixed-step
  // solver, whose h states no tolerance): the result depends on it.
  bool depends = false;
};

// `first` holds the rows of the run as loaded (options as given). Throws
// SimulationError when the second run fails.
ToleranceReport CheckTolerance(const LoadedDiagram& loaded, const MemorySink& first);

// One paragraph for the user.
std::string Describe(const ToleranceReport& report);

}  // namespace blockflow
