#include "blockflow/solvers/fixed_step.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "blockflow/solvers/ode_system.h"

namespace blockflow {

long CountFixedSteps(const char* solver, double t, double t_stop, double h,
                     long max_num_steps) {
  const double ratio = (t_stop - t) / h;
  double needed = std::nearbyint(ratio);
  if (needed < 1.0 || std::fabs(ratio - needed) > 1e-6 * std::max(1.0, ratio))
    needed = std::max(1.0, std::ceil(ratio));
  if (!(needed <= static_cast<double>(max_num_steps))) {
    std::ostringstream os;
    os << solver << " needs " << needed << " steps of h = " << h << " s to reach t = " << t_stop
       << " s, more than max_num_steps = " << max_num_steps;
    throw SolverError(t, os.str());
  }
  return static_cast<long>(needed);
}

}  // namespace blockflow
