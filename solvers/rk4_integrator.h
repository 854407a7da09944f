// The classical fixed-step Runge-Kutta method (`ode4`, step h).
//
// Each interval [t, t_stop] between major steps is split into equal steps
// of at most h, ending exactly at t_stop, as every fixed-step solver does
// (CountFixedSteps, solvers/fixed_step.h); an interval that needs more
// than max_num_steps steps fails before any step is taken. Zero crossings
// are found at step ends (solvers/step_crossings.h).
#pragma once

#include <vector>

#include "blockflow/solvers/solver_config.h"
#include "blockflow/solvers/step_crossings.h"

namespace blockflow {

class Rk4Integrator final : public ContinuousSolver {
 public:
  Rk4Integrator(OdeSystem& system, double h,
                long max_num_steps = SolverConfig().max_num_steps);

  void Reset(double t0, const double* x0) override;
  Advance AdvanceTo(double t_stop, double* x) override;
  const int* crossings() const override { return crossings_.crossings(); }
  SolverStats stats() const override { return stats_; }

 private:
  OdeSystem* system_;
  double h_;
  long max_num_steps_;
  double t_ = 0.0;
  std::vector<double> x_, k1_, k2_, k3_, k4_, tmp_;
  SolverStats stats_;
  StepCrossings crossings_;
};

}  // namespace blockflow
