// Options of the continuous solver, from a diagram's `solver:` section
// (docs/semantics.md gives the defaults).
#pragma once

#include <memory>
#include <string>

#include "blockflow/solvers/ode_system.h"

namespace blockflow {

struct SolverStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  long restarts = 0;
};

struct SolverConfig {
  enum class Type { kCvode, kOde4 };
  enum class Method { kBdf, kAdams };
  enum class Iteration { kNewton, kFixedPoint };

  Type type = Type::kCvode;
  Method method = Method::kBdf;           // CVODE only
  Iteration iteration = Iteration::kNewton;  // CVODE only; Newton uses a dense solver
  double rtol = 1e-6;
  double atol = 1e-8;
  double max_step = 0.0;       // 0: no limit
  long max_num_steps = 100000; // per interval between major steps (CVODE and ode4)
  // kOnChange restarts the solver at a major step only when an output that
  // is held between major steps changed there (docs/semantics.md allows it);
  // kAlways restarts at every major step.
  enum class Restart { kOnChange, kAlways };
  Restart restart = Restart::kOnChange;
  double h = 1e-3;             // ode4 step

  // Throws std::invalid_argument saying what is wrong.
  void Validate() const;
};

// The interface every continuous solver offers to the simulator.
class ContinuousSolver {
 public:
  virtual ~ContinuousSolver() = default;
  // Starts (or restarts) the integration at t0 from x0.
  virtual void Reset(double t0, const double* x0) = 0;
  // Integrates from the current time to exactly t_stop and writes the state
  // into x. Throws SolverError on failure, or rethrows what the system threw.
  virtual void AdvanceTo(double t_stop, double* x) = 0;
  virtual SolverStats stats() const = 0;
};

// A solver for `system` as configured (system must outlive it).
std::unique_ptr<ContinuousSolver> MakeSolver(const SolverConfig& config,
                                             OdeSystem& system);

}  // namespace blockflow
