// The fixed-step solvers ode1 to ode8 through the ContinuousSolver
// interface: the order of each measured against e^{A t} x0 (halving h
// divides the error by about 2^p), polynomial exactness, the stages a step
// evaluates, how an interval is split, max_num_steps, and zero crossings at
// step ends. ode4 (Rk4Integrator, tests/solvers/rk4_test.cc) is measured
// with the others.
#include "blockflow/solvers/explicit_rk_integrator.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "blockflow/solvers/ode_system.h"
#include "blockflow/solvers/solver_config.h"

namespace blockflow {
namespace {

using Type = SolverConfig::Type;

// x' = A x, eigenvalues -0.5 +- 2i; records when it is evaluated.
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

SolverConfig FixedStep(Type type, double h) {
  SolverConfig c;
  c.type = type;
  c.h = h;
  return c;
}

// A fixed-step solver, its order, and the steps at which its order is
// measured: coarse enough that rounding (~1e-15) stays far below the error.
struct Method {
  const char* name;
  Type type;
  int order;
  int evaluations_per_step;
  double h;  // the order is measured from h to h / 2 to h / 4
};

const Method kMethods[] = {
    {"ode1", Type::kOde1, 1, 1, 0.01},  {"ode2", Type::kOde2, 2, 2, 0.02},
    {"ode3", Type::kOde3, 3, 3, 0.05},  {"ode4", Type::kOde4, 4, 4, 0.1},
    {"ode5", Type::kOde5, 5, 6, 0.125}, {"ode8", Type::kOde8, 8, 12, 0.5},
};

std::string NameOf(const testing::TestParamInfo<Method>& info) { return info.param.name; }
void PrintTo(const Method& m, std::ostream* os) { *os << m.name; }

class FixedStepTest : public testing::TestWithParam<Method> {};

// The error at t = 5, integrating in intervals of 0.5 (h divides them).
double ErrorAtFive(Type type, double h) {
  LinearSystem system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(FixedStep(type, h), system);
  double x[2] = {kX0[0], kX0[1]};
  solver->Reset(0.0, x);
  for (int k = 1; k <= 10; ++k) solver->AdvanceTo(0.5 * k, x);
  const Eigen::Vector2d e = system.Exact(5.0, kX0);
  return std::hypot(x[0] - e[0], x[1] - e[1]);
}

TEST_P(FixedStepTest, HalvingTheStepDividesTheErrorByTwoToTheOrder) {
  const Method& m = GetParam();
  const double e1 = ErrorAtFive(m.type, m.h);
  const double e2 = ErrorAtFive(m.type, m.h / 2.0);
  const double e3 = ErrorAtFive(m.type, m.h / 4.0);
  const double p12 = std::log2(e1 / e2);
  const double p23 = std::log2(e2 / e3);
  EXPECT_GE(p12, m.order - 0.3) << e1 << " " << e2;
  EXPECT_LE(p12, m.order + 0.5) << e1 << " " << e2;
  EXPECT_GE(p23, m.order - 0.3) << e2 << " " << e3;
  EXPECT_LE(p23, m.order + 0.5) << e2 << " " << e3;
  // Rounding is far below: the smallest error still tells the order.
  EXPECT_GT(e3, 1e-12);
  RecordProperty("observed_order_h", std::to_string(p12));
  RecordProperty("observed_order_h_2", std::to_string(p23));
  std::cout << m.name << ": errors " << e1 << " " << e2 << " " << e3 << ", observed order "
            << p12 << " " << p23 << "\n";
}

TEST_P(FixedStepTest, ExactForAPolynomialOfDegreeOrderMinusOne) {
  // x' = t^(p-1): a method of order p integrates it exactly, even with a
  // coarse step; x = t^p / p.
  class Monomial final : public OdeSystem {
   public:
    explicit Monomial(int degree) : degree_(degree) {}
    int size() const override { return 1; }
    void CalcRhs(double t, const double*, double* xdot) override {
      xdot[0] = std::pow(t, degree_);
    }

   private:
    int degree_;
  };
  const Method& m = GetParam();
  Monomial system(m.order - 1);
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(FixedStep(m.type, 0.25), system);
  double x = 0.0;
  solver->Reset(0.0, &x);
  for (int k = 1; k <= 8; ++k) {
    const double t = 0.5 * k;
    solver->AdvanceTo(t, &x);
    const double exact = std::pow(t, m.order) / m.order;
    EXPECT_NEAR(x, exact, 1e-13 * std::max(1.0, exact)) << "t = " << t;
  }
  // One degree more is not exact: one step of h = 1 misses 1 / (p + 1) by
  // the quadrature error of the weights, so the test can tell.
  Monomial higher(m.order);
  solver = MakeSolver(FixedStep(m.type, 1.0), higher);
  x = 0.0;
  solver->Reset(0.0, &x);
  solver->AdvanceTo(1.0, &x);
  EXPECT_GT(std::fabs(x - 1.0 / (m.order + 1)), 1e-6) << x;
}

TEST_P(FixedStepTest, EvaluatesOnlyTheStagesTheSolutionUses) {
  const Method& m = GetParam();
  LinearSystem system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(FixedStep(m.type, 0.1), system);
  double x[2] = {kX0[0], kX0[1]};
  solver->Reset(0.0, x);
  solver->AdvanceTo(1.0, x);
  EXPECT_EQ(solver->stats().steps, 10);
  EXPECT_EQ(solver->stats().rhs_evaluations, 10 * m.evaluations_per_step);
  EXPECT_EQ(static_cast<long>(system.times_.size()), 10 * m.evaluations_per_step);
  // Each step starts with f(t, x) and evaluates nothing beyond its end.
  for (int s = 0; s < 10; ++s) {
    const double t = system.times_[s * m.evaluations_per_step];
    EXPECT_NEAR(t, 0.1 * s, 1e-15) << "step " << s;
    for (int i = 0; i < m.evaluations_per_step; ++i)
      EXPECT_LE(system.times_[s * m.evaluations_per_step + i], t + 0.1 + 1e-15);
  }
}

TEST_P(FixedStepTest, SplitsEachIntervalIntoEqualStepsEndingAtTheStopTime) {
  const Method& m = GetParam();
  LinearSystem system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(FixedStep(m.type, 0.3), system);
  double x[2] = {kX0[0], kX0[1]};
  solver->Reset(0.0, x);
  // ceil(1 / 0.3) = 4 steps of 0.25, none evaluated beyond t = 1.
  EXPECT_FALSE(solver->AdvanceTo(1.0, x).crossing);
  EXPECT_EQ(solver->stats().steps, 4);
  EXPECT_LE(*std::max_element(system.times_.begin(), system.times_.end()), 1.0);
  for (int s = 0; s < 4; ++s)
    EXPECT_DOUBLE_EQ(system.times_[s * m.evaluations_per_step], 0.25 * s);

  // An interval that h divides up to rounding gets exactly that many steps.
  std::unique_ptr<ContinuousSolver> fine = MakeSolver(FixedStep(m.type, 0.001), system);
  fine->Reset(0.0, x);
  fine->AdvanceTo(0.02, x);
  EXPECT_EQ(fine->stats().steps, 20);
  fine->AdvanceTo(0.04, x);
  EXPECT_EQ(fine->stats().steps, 40);
}

TEST_P(FixedStepTest, LandsExactlyOnUnevenStopTimes) {
  const Method& m = GetParam();
  LinearSystem system;
  // Steps of at most 1e-3 to t ~ 1: a global error ~ (h |lambda|)^p with
  // |lambda| ~ 2, or rounding for ode4 and beyond.
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(FixedStep(m.type, 1e-3), system);
  double x[2] = {kX0[0], kX0[1]};
  solver->Reset(0.0, x);
  const double tolerance = std::max(1e-11, 3.0 * std::pow(2.1e-3, m.order));
  for (int k = 1; k <= 30; ++k) {
    const double t = 0.0371 * k;
    system.times_.clear();
    EXPECT_EQ(solver->AdvanceTo(t, x).t, t);
    EXPECT_LE(*std::max_element(system.times_.begin(), system.times_.end()), t);
    const Eigen::Vector2d e = system.Exact(t, kX0);
    EXPECT_NEAR(x[0], e[0], tolerance) << "t = " << t;
    EXPECT_NEAR(x[1], e[1], tolerance) << "t = " << t;
  }
}

TEST_P(FixedStepTest, TooManyStepsFailBeforeAnyStep) {
  const Method& m = GetParam();
  LinearSystem system;
  SolverConfig config = FixedStep(m.type, 0.001);
  config.max_num_steps = 999;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(config, system);
  double x[2] = {kX0[0], kX0[1]};
  solver->Reset(0.5, x);
  try {
    solver->AdvanceTo(1.5, x);
    ADD_FAILURE() << "no exception";
  } catch (const SolverError& e) {
    EXPECT_EQ(e.time(), 0.5);
    EXPECT_NE(std::string(e.what()).find(std::string(m.name) + " needs 1000 steps"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(system.times_.empty());
  EXPECT_EQ(solver->stats().steps, 0);

  config.max_num_steps = 1000;
  solver = MakeSolver(config, system);
  solver->Reset(0.5, x);
  EXPECT_EQ(solver->AdvanceTo(1.5, x).t, 1.5);
  EXPECT_EQ(solver->stats().steps, 1000);
}

// x' = 1 from x = 0, with g = x - 0.35 (both directions) and g = 0.75 - x
// (rising only, so that its crossing at 0.75 does not count).
class Ramp final : public OdeSystem {
 public:
  int size() const override { return 1; }
  void CalcRhs(double, const double*, double* xdot) override { xdot[0] = 1.0; }
  int num_zero_crossings() const override { return 2; }
  const int* zero_crossing_directions() const override { return directions_; }
  void CalcZeroCrossings(double, const double* x, double* g) override {
    g[0] = x[0] - 0.35;
    g[1] = 0.75 - x[0];
  }

 private:
  const int directions_[2] = {0, 1};
};

TEST_P(FixedStepTest, StopsAtTheEndOfTheStepWhereAFunctionCrossed) {
  const Method& m = GetParam();
  Ramp system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(FixedStep(m.type, 0.1), system);
  double x = 0.0;
  solver->Reset(0.0, &x);
  // g0 crosses inside the step (0.3, 0.4]: the solver stops at its end.
  Advance advance = solver->AdvanceTo(1.0, &x);
  EXPECT_TRUE(advance.crossing);
  EXPECT_NEAR(advance.t, 0.4, 1e-15);
  EXPECT_NEAR(x, 0.4, 1e-15);
  EXPECT_EQ(solver->crossings()[0], 1);
  EXPECT_EQ(solver->crossings()[1], 0);
  EXPECT_EQ(solver->stats().steps, 4);
  EXPECT_EQ(solver->stats().zero_crossings, 1);
  // The rest of the interval: g1 falls through zero, which it does not count.
  advance = solver->AdvanceTo(1.0, &x);
  EXPECT_FALSE(advance.crossing);
  EXPECT_EQ(advance.t, 1.0);
  EXPECT_NEAR(x, 1.0, 1e-14);
  EXPECT_EQ(solver->stats().steps, 10);

  // A crossing in the last step of an interval stops at t_stop.
  x = 0.0;
  solver->Reset(0.0, &x);
  advance = solver->AdvanceTo(0.4, &x);
  EXPECT_TRUE(advance.crossing);
  EXPECT_EQ(advance.t, 0.4);
  EXPECT_EQ(solver->crossings()[0], 1);
}

TEST_P(FixedStepTest, ResetRestartsFromTheGivenState) {
  const Method& m = GetParam();
  LinearSystem system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(FixedStep(m.type, 0.01), system);
  double x[2] = {kX0[0], kX0[1]};
  solver->Reset(0.0, x);
  solver->AdvanceTo(2.0, x);
  const double first[2] = {x[0], x[1]};
  x[0] = kX0[0];
  x[1] = kX0[1];
  solver->Reset(7.0, x);
  solver->AdvanceTo(9.0, x);
  // Autonomous: the same steps from another start time give the same state.
  EXPECT_EQ(x[0], first[0]);
  EXPECT_EQ(x[1], first[1]);
  EXPECT_EQ(solver->stats().restarts, 2);
}

INSTANTIATE_TEST_SUITE_P(Solvers, FixedStepTest, testing::ValuesIn(kMethods), NameOf);

TEST(ExplicitRkIntegratorTest, TablesHaveTheirOrderAndSkipUnusedStages) {
  LinearSystem system;
  for (const Method& m : kMethods) {
    if (m.type == Type::kOde4) continue;
    ExplicitRkIntegrator solver(system, m.type, 0.1);
    EXPECT_EQ(solver.order(), m.order) << m.name;
    EXPECT_EQ(solver.evaluations_per_step(), m.evaluations_per_step) << m.name;
  }
}

TEST(ExplicitRkIntegratorTest, TakesOnlyItsOwnTypes) {
  LinearSystem system;
  EXPECT_THROW(ExplicitRkIntegrator(system, Type::kOde4, 0.1), std::invalid_argument);
  EXPECT_THROW(ExplicitRkIntegrator(system, Type::kOde45, 0.1), std::invalid_argument);
}

TEST(ExplicitRkIntegratorTest, ExceptionFromRhsPropagatesUnchanged) {
  class Throwing final : public OdeSystem {
   public:
    int size() const override { return 1; }
    void CalcRhs(double t, const double*, double* xdot) override {
      if (t > 0.5) throw RecoverableRhsError("not finite");
      xdot[0] = 1.0;
    }
  } system;
  ExplicitRkIntegrator solver(system, Type::kOde5, 0.1);
  double x = 0.0;
  solver.Reset(0.0, &x);
  // A fixed step cannot be retried smaller: even a recoverable error stops it.
  EXPECT_THROW(solver.AdvanceTo(1.0, &x), RecoverableRhsError);
}

}  // namespace
}  // namespace blockflow
