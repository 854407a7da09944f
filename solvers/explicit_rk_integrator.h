// Simulink's fixed-step explicit Runge-Kutta solvers other than ode4 (which
// is Rk4Integrator), one Butcher table each, step h:
//
//   type  method                 order  table                          stages  evaluated
//   ode1  Euler                    1    written out                       1        1
//   ode2  Heun                     2    ARKODE_HEUN_EULER_2_1_2           2        2
//   ode3  Bogacki-Shampine         3    ARKODE_BOGACKI_SHAMPINE_4_2_3     4        3
//   ode5  Dormand-Prince           5    ARKODE_DORMAND_PRINCE_7_4_5       7        6
//   ode8  Fehlberg                 8    ARKODE_FEHLBERG_13_7_8           13       12
//
// The tables are SUNDIALS' (ARKodeButcherTable_LoadERK), copied at
// construction. Each is an embedded pair of orders q(p); the solution uses
// the weights b of the method's order q, never the embedding d, which only
// an error estimate needs. A stage is evaluated only when the solution
// uses it (b_i != 0) or an evaluated later stage reads it (a_ji != 0), so
// Bogacki-Shampine's and Dormand-Prince's last stage (first same as last,
// for the embedding) and Fehlberg's 11th (order 7 only) are skipped; each
// step costs `evaluated` right-hand sides. Simulink's ode8 is
// Dormand-Prince 8(7); SUNDIALS 6.4 has no such table, and Fehlberg's is
// of the same order.
//
// As Rk4Integrator: each interval between major steps is split into equal
// steps of at most h ending exactly at t_stop (CountFixedSteps,
// solvers/fixed_step.h), an interval that needs more than max_num_steps
// steps fails before any step, and zero crossings are found at step ends
// (solvers/step_crossings.h). AdvanceTo allocates nothing.
#pragma once

#include <vector>

#include "blockflow/solvers/solver_config.h"
#include "blockflow/solvers/step_crossings.h"

namespace blockflow {

class ExplicitRkIntegrator final : public ContinuousSolver {
 public:
  // type is kOde1, kOde2, kOde3, kOde5 or kOde8; any other is a
  // std::invalid_argument.
  ExplicitRkIntegrator(OdeSystem& system, SolverConfig::Type type, double h,
                       long max_num_steps = SolverConfig().max_num_steps);

  void Reset(double t0, const double* x0) override;
  Advance AdvanceTo(double t_stop, double* x) override;
  const int* crossings() const override { return crossings_.crossings(); }
  SolverStats stats() const override { return stats_; }

  // The method's order of accuracy q.
  int order() const { return order_; }
  // Right-hand-side evaluations per step: the stages evaluated.
  int evaluations_per_step() const { return static_cast<int>(stages_.size()); }

 private:
  // a_ij k_j (or b_j k_j) with a non-zero coefficient.
  struct Term {
    int stage;
    double coefficient;
  };
  // A stage evaluated: f(t + c h, x + h sum of its terms).
  struct Stage {
    int index;
    double c;
    std::vector<Term> terms;
  };

  // One step of h from (t, x_) into x_.
  void Step(double t, double h);

  OdeSystem* system_;
  const char* name_;
  int order_ = 0;
  std::vector<Stage> stages_;  // in order
  std::vector<Term> weights_;  // x += h sum of b_j k_j
  double h_;
  long max_num_steps_;
  double t_ = 0.0;
  std::vector<double> x_, stage_x_;
  std::vector<double> k_;  // stage i's derivative at k_[i * n]
  SolverStats stats_;
  StepCrossings crossings_;
};

}  // namespace blockflow
