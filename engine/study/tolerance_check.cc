#include "blockflow/engine/study/tolerance_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "blockflow/engine/simulator.h"

namespace blockflow {

ToleranceReport CheckTolerance(const LoadedDiagram& loaded, const MemorySink& first) {
  ToleranceReport r;
  SimulationOptions options = loaded.options;
  r.tighter = options.solver;
  r.tighter.rtol /= 10.0;
  r.tighter.atol /= 10.0;
  r.tighter.h /= 10.0;
  r.tighter.max_num_steps = std::min<long>(r.tighter.max_num_steps * 10, 2147483647L);
  options.solver = r.tighter;
  Simulator sim(*loaded.diagram, options);
  MemorySink second(first.num_rows());
  sim.SetLog(loaded.log_signals, &second);
  sim.Run();
  const size_t rows = std::min(first.num_rows(), second.num_rows());
  const size_t columns = first.columns().size();
  for (size_t c = 0; c < columns; ++c) {
    double scale = 0.0, largest = -1.0, when = 0.0;
    for (size_t k = 0; k < rows; ++k) {
      scale = std::max(scale, std::fabs(first.value(k, c)));
      const double d = std::fabs(first.value(k, c) - second.value(k, c));
      if (d > largest) {
        largest = d;
        when = first.times()[k];
      }
    }
    const double relative = largest / std::max(scale, loaded.options.solver.atol);
    if (r.column.empty() || relative > r.relative) {
      r.column = first.columns()[c];
      r.largest = largest;
      r.time = when;
      r.scale = scale;
      r.relative = relative;
    }
  }
  const SolverConfig& given = loaded.options.solver;
  const double bound = IsFixedStep(given.type) ? 1e-3 : 100.0 * given.rtol;
  r.depends = r.relative > bound;
  return r;
}

std::string Describe(const ToleranceReport& r) {
  std::ostringstream os;
  os.precision(3);
  os << "tolerance check: ran again with ";
  if (IsFixedStep(r.tighter.type)) os << "h = " << r.tighter.h << " s";
  else os << "rtol = " << r.tighter.rtol << ", atol = " << r.tighter.atol;
  if (r.column.empty()) {
    os << "; nothing is logged to compare";
    return os.str();
  }
  os << ": the largest difference is " << r.largest << " in " << r.column << " at t = " << r.time
     << " s (" << r.relative << " of its largest value, " << r.scale << ")";
  if (r.depends)
    os << "\nwarning: the result depends on the solver's tolerance; tighten it (--set solver.rtol=...) "
          "until this check agrees";
  else
    os << "; the result does not depend on the tolerance";
  return os.str();
}

}  // namespace blockflow
