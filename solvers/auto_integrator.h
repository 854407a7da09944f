// `auto`: ode45 (ARKODE ERKStep, Dormand-Prince) that switches to ode15s
// (CVODE BDF, Newton with a dense solver) when the problem proves stiff.
//
// The rule (docs/solvers.md): ode45 integrates each interval between major
// steps in runs of kStiffSteps steps. A run that ends short of the interval
// (and not at a crossing), with at least kMinRejected of its steps
// rejected by the error test, is the mark of an explicit method held at
// its stability limit: its step is set by stability, not accuracy, so the
// controller keeps pushing it past the limit and failing (on Robertson's
// problem ode45 rejects 1 to 2 % of its steps). Then auto switches to
// ode15s from the time and state ode45 reached, and stays on it; a restart
// at an earlier time (a new run) starts again with ode45. A smooth
// non-stiff interval that takes many steps, its step set by accuracy,
// rejects none of them and stays on ode45.
//
// stats() is the sum of both solvers' (the switch counts as a restart of
// ode15s), notes() says when and why it switched, in one sentence.
#pragma once

#include <memory>
#include <string>

#include "blockflow/solvers/arkode_integrator.h"
#include "blockflow/solvers/cvode_integrator.h"
#include "blockflow/solvers/solver_config.h"

namespace blockflow {

class AutoIntegrator final : public ContinuousSolver {
 public:
  static constexpr long kStiffSteps = 500;
  static constexpr long kMinRejected = 1;

  AutoIntegrator(OdeSystem& system, const SolverConfig& config);

  void Reset(double t0, const double* x0) override;
  void ForgetStepSize() override;
  Advance AdvanceTo(double t_stop, double* x) override;
  const int* crossings() const override;
  SolverStats stats() const override;
  std::string notes() const override { return notes_; }

  // The time of the switch to ode15s, or a negative number before it.
  double switch_time() const { return bdf_ ? switch_time_ : -1.0; }

 private:
  void SwitchToBdf(double t, const double* x, long steps, long rejected);

  OdeSystem* system_;
  SolverConfig config_;
  ArkodeIntegrator ode45_;
  std::unique_ptr<CvodeIntegrator> bdf_;  // made at the switch
  bool on_bdf_ = false;
  double switch_time_ = 0.0;
  std::string notes_;
};

}  // namespace blockflow
