// The fixed-step RK4 solver (`ode4`) through the ContinuousSolver
// interface: against e^{A t} x0, its fourth order (halving h divides the
// error by about 2^4 = 16), polynomial exactness, and how it splits an
// interval.
#include "blockflow/solvers/rk4_integrator.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "blockflow/solvers/ode_system.h"
#include "blockflow/solvers/solver_config.h"

namespace blockflow {
namespace {

// x' = A x, eigenvalues -0.5 +- 2i.
class LinearSystem final : public OdeSystem {
 public:
  LinearSystem() { a_ << -0.5, 2.0, -2.0, -0.5; }
  int size() const override { return 2; }
  void CalcRhs(double t, const double* x, double* xdot) override {
    times_.push_back(t);
    xdot[0] = a_(0, 0) * x[0] + a_(0, 1) * x[1];
    xdot[1] = a_(1, 0) * x[0] + a_(1, 1) * x[1];
  }
  Eigen::Vector2d Exact(double t, const Eigen::Vector2d& x0) const {
    return (a_ * t).exp() * x0;
  }
  std::vector<double> times_;

 private:
  Eigen::Matrix2d a_;
};

const Eigen::Vector2d kX0(1.0, 0.0);

SolverConfig Ode4(double h) {
  SolverConfig c;
  c.type = SolverConfig::Type::kOde4;
  c.h = h;
  return c;
}

// The error at t = 5, integrating in intervals of 0.5 (h divides them).
double ErrorAtFive(double h) {
  LinearSystem system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(Ode4(h), system);
  double x[2] = {kX0[0], kX0[1]};
  solver->Reset(0.0, x);
  for (int k = 1; k <= 10; ++k) solver->AdvanceTo(0.5 * k, x);
  const Eigen::Vector2d e = system.Exact(5.0, kX0);
  return std::hypot(x[0] - e[0], x[1] - e[1]);
}

TEST(Rk4IntegratorTest, MatchesMatrixExponential) {
  // Local error ~ (h |lambda|)^5 / 120 per step: 1e-3 steps give ~1e-13.
  EXPECT_LT(ErrorAtFive(1e-3), 1e-11);
  EXPECT_LT(ErrorAtFive(1e-2), 1e-8);
}

TEST(Rk4IntegratorTest, HalvingTheStepDividesTheErrorBySixteen) {
  const double e1 = ErrorAtFive(0.1);
  const double e2 = ErrorAtFive(0.05);
  const double e3 = ErrorAtFive(0.025);
  // Fourth order: the ratio tends to 2^4 = 16 as h -> 0.
  EXPECT_NEAR(e1 / e2, 16.0, 2.0) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 16.0, 1.0) << e2 << " " << e3;
  RecordProperty("ratio_h_0.1_to_0.05", std::to_string(e1 / e2));
  RecordProperty("ratio_h_0.05_to_0.025", std::to_string(e2 / e3));
}

TEST(Rk4IntegratorTest, ExactForACubicRightHandSide) {
  // x' = t^3: RK4 is Simpson's rule here, exact for cubics even with a
  // coarse step; x = t^4 / 4.
  class Cubic final : public OdeSystem {
   public:
    int size() const override { return 1; }
    void CalcRhs(double t, const double*, double* xdot) override { xdot[0] = t * t * t; }
  } system;
  Rk4Integrator rk4(system, 0.25);
  double x = 0.0;
  rk4.Reset(0.0, &x);
  for (int k = 1; k <= 8; ++k) {
    const double t = 0.5 * k;
    rk4.AdvanceTo(t, &x);
    EXPECT_NEAR(x, t * t * t * t / 4.0, 1e-12 * std::max(1.0, x)) << "t = " << t;
  }
}

TEST(Rk4IntegratorTest, SplitsEachIntervalIntoEqualStepsEndingAtTheStopTime) {
  LinearSystem system;
  Rk4Integrator rk4(system, 0.3);
  double x[2] = {kX0[0], kX0[1]};
  rk4.Reset(0.0, x);
  rk4.AdvanceTo(1.0, x);
  // ceil(1 / 0.3) = 4 steps of 0.25: evaluations at 0, 0.125 (twice), 0.25
  // for each step, the last at exactly 1, none beyond.
  EXPECT_EQ(rk4.stats().steps, 4);
  EXPECT_EQ(rk4.stats().rhs_evaluations, 16);
  ASSERT_EQ(system.times_.size(), 16u);
  EXPECT_EQ(system.times_.back(), 1.0);
  EXPECT_LE(*std::max_element(system.times_.begin(), system.times_.end()), 1.0);
  for (int s = 0; s < 4; ++s) EXPECT_DOUBLE_EQ(system.times_[4 * s], 0.25 * s);

  // An interval that h divides up to rounding gets exactly that many steps.
  Rk4Integrator fine(system, 0.001);
  fine.Reset(0.0, x);
  fine.AdvanceTo(0.02, x);
  EXPECT_EQ(fine.stats().steps, 20);
  fine.AdvanceTo(0.04, x);
  EXPECT_EQ(fine.stats().steps, 40);
}

TEST(Rk4IntegratorTest, LandsExactlyOnUnevenStopTimes) {
  LinearSystem system;
  Rk4Integrator rk4(system, 1e-3);
  double x[2] = {kX0[0], kX0[1]};
  rk4.Reset(0.0, x);
  for (int k = 1; k <= 30; ++k) {
    const double t = 0.0371 * k;
    system.times_.clear();
    rk4.AdvanceTo(t, x);
    EXPECT_LE(*std::max_element(system.times_.begin(), system.times_.end()), t);
    const Eigen::Vector2d e = system.Exact(t, kX0);
    EXPECT_NEAR(x[0], e[0], 1e-11) << "t = " << t;
    EXPECT_NEAR(x[1], e[1], 1e-11) << "t = " << t;
  }
}

TEST(Rk4IntegratorTest, ResetRestarts) {
  LinearSystem system;
  Rk4Integrator rk4(system, 0.01);
  double x[2] = {kX0[0], kX0[1]};
  rk4.Reset(0.0, x);
  rk4.AdvanceTo(2.0, x);
  const double first[2] = {x[0], x[1]};
  x[0] = kX0[0];
  x[1] = kX0[1];
  rk4.Reset(0.0, x);
  rk4.AdvanceTo(2.0, x);
  EXPECT_EQ(x[0], first[0]);
  EXPECT_EQ(x[1], first[1]);

  const Eigen::Vector2d y0(0.5, -1.0);
  x[0] = y0[0];
  x[1] = y0[1];
  rk4.Reset(7.0, x);
  rk4.AdvanceTo(8.0, x);
  // 100 steps of local error ~ (0.01 |lambda|)^5 / 120 |y0|: ~1e-8 in all.
  const Eigen::Vector2d e = system.Exact(1.0, y0);
  EXPECT_NEAR(x[0], e[0], 2e-8);
  EXPECT_NEAR(x[1], e[1], 2e-8);
  EXPECT_EQ(rk4.stats().restarts, 3);
}

TEST(Rk4IntegratorTest, ExceptionFromRhsPropagatesUnchanged) {
  class Throwing final : public OdeSystem {
   public:
    int size() const override { return 1; }
    void CalcRhs(double t, const double*, double* xdot) override {
      if (t > 0.5) throw std::domain_error("rhs broke");
      xdot[0] = 1.0;
    }
  } system;
  Rk4Integrator rk4(system, 0.1);
  double x = 0.0;
  rk4.Reset(0.0, &x);
  try {
    rk4.AdvanceTo(1.0, &x);
    ADD_FAILURE() << "no exception";
  } catch (const std::domain_error& e) {
    EXPECT_STREQ(e.what(), "rhs broke");
  }
}

TEST(Rk4IntegratorTest, RecoverableErrorIsFatalForAFixedStep) {
  class Throwing final : public OdeSystem {
   public:
    int size() const override { return 1; }
    void CalcRhs(double, const double*, double*) override {
      throw RecoverableRhsError("not finite");
    }
  } system;
  Rk4Integrator rk4(system, 0.1);
  double x = 0.0;
  rk4.Reset(0.0, &x);
  EXPECT_THROW(rk4.AdvanceTo(1.0, &x), RecoverableRhsError);
}

}  // namespace
}  // namespace blockflow
