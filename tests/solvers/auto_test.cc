// `auto` on problems that are not stiff: it must stay on ode45, exactly as
// ode45 alone would run. Robertson's stiff problem, where it must switch,
// is in robertson_test.cc.
#include "blockflow/solvers/auto_integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "blockflow/solvers/ode_system.h"
#include "blockflow/solvers/solver_config.h"

namespace blockflow {
namespace {

// x0' = x1, x1' = -x0: cos t.
class Oscillator final : public OdeSystem {
 public:
  int size() const override { return 2; }
  void CalcRhs(double, const double* x, double* xdot) override {
    xdot[0] = x[1];
    xdot[1] = -x[0];
  }
};

SolverConfig Config(SolverConfig::Type type, double tol) {
  SolverConfig c;
  c.type = type;
  c.rtol = tol;
  c.atol = tol;
  return c;
}

TEST(AutoTest, StaysOnOde45ThroughALongNonStiffIntervalAndMatchesIt) {
  // One interval of 200 s at rtol 1e-10: some thousands of ode45 steps,
  // far beyond kStiffSteps, but set by accuracy, so none is rejected.
  for (double t_end : {200.0}) {
    Oscillator system_auto, system_ode45;
    AutoIntegrator solver(system_auto, Config(SolverConfig::Type::kAuto, 1e-10));
    std::unique_ptr<ContinuousSolver> ode45 =
        MakeSolver(Config(SolverConfig::Type::kOde45, 1e-10), system_ode45);
    double x[2] = {1.0, 0.0}, y[2] = {1.0, 0.0};
    solver.Reset(0.0, x);
    ode45->Reset(0.0, y);
    solver.AdvanceTo(t_end, x);
    ode45->AdvanceTo(t_end, y);
    EXPECT_GT(solver.stats().steps, AutoIntegrator::kStiffSteps);
    EXPECT_LT(solver.switch_time(), 0.0) << solver.notes();
    EXPECT_EQ(solver.notes(), "");
    // The same steps as ode45 alone: the runs of kStiffSteps steps continue
    // where the last stopped, bit for bit.
    EXPECT_EQ(x[0], y[0]);
    EXPECT_EQ(x[1], y[1]);
    EXPECT_EQ(solver.stats().steps, ode45->stats().steps);
    EXPECT_NEAR(x[0], std::cos(t_end), 1e-7);
  }
}

TEST(AutoTest, StaysOnOde45AcrossRestartsAtSampleHits) {
  Oscillator system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(Config(SolverConfig::Type::kAuto, 1e-8), system);
  double x[2] = {1.0, 0.0};
  solver->Reset(0.0, x);
  for (int k = 1; k <= 500; ++k) {
    if (k % 2 == 0) solver->Reset(0.02 * (k - 1), x);
    solver->AdvanceTo(0.02 * k, x);
  }
  EXPECT_EQ(solver->notes(), "");
  EXPECT_EQ(solver->stats().jacobian_evaluations, 0);  // never on ode15s
  EXPECT_EQ(solver->stats().restarts, 251);  // the start and 250 hits
  EXPECT_NEAR(x[0], std::cos(10.0), 1e-6);
}

}  // namespace
}  // namespace blockflow
