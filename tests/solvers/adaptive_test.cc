// Every variable-step solver by its name (docs/solvers.md), through
// MakeSolver and the ContinuousSolver interface, against analytic
// solutions: a harmonic oscillator, x' = A x by Eigen's matrix exponential,
// and the time of a located zero crossing.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <ostream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "blockflow/solvers/ode_system.h"
#include "blockflow/solvers/solver_config.h"

namespace blockflow {
namespace {

using Type = SolverConfig::Type;

struct Adaptive {
  const char* name;
  Type type;
  SolverConfig::Iteration iteration;
  // The tightest tolerance the tests ask of it: ode23tb is of order 2, and
  // 1e-10 would take it some 10^5 steps a second.
  double tightest;
  // The global error allowed, in tolerances. Each step's local error is
  // held to the tolerance, so the global error grows with the number of
  // steps: a modest multiple for the high orders, more for TR-BDF2 (order
  // 2) and BDF (which restarts at order 1 and damps an oscillation).
  double global_factor = 100.0;
  // How close the first located crossing must be at rtol 1e-12. ARKODE
  // finds roots on its dense output, a Hermite polynomial of degree at
  // most 5: for ode78, whose steps are long, that interpolant (not the
  // method) sets the accuracy (measured: 3.6e-9).
  double root_tolerance = 1e-9;
};
void PrintTo(const Adaptive& a, std::ostream* os) { *os << a.name; }

constexpr auto kNewton = SolverConfig::Iteration::kNewton;
const Adaptive kAdaptive[] = {
    {"ode45", Type::kOde45, kNewton, 1e-10},
    {"ode23", Type::kOde23, kNewton, 1e-10},
    {"ode78", Type::kOde78, kNewton, 1e-10, 100.0, 1e-8},
    {"ode15s", Type::kOde15s, kNewton, 1e-10, 3000.0},
    {"ode113", Type::kOde113, kNewton, 1e-10},
    {"ode23tb", Type::kOde23tb, kNewton, 1e-8, 3000.0},
    {"ode23tb_fixed_point", Type::kOde23tb, SolverConfig::Iteration::kFixedPoint, 1e-8, 3000.0},
    {"auto", Type::kAuto, kNewton, 1e-10},
};

SolverConfig Config(const Adaptive& a, double tol) {
  SolverConfig c;
  c.type = a.type;
  c.iteration = a.iteration;
  c.rtol = tol;
  c.atol = tol;
  return c;
}

// x' = A x with A = [[-0.5, 2], [-2, -0.5]]: a decaying rotation.
class LinearSystem final : public OdeSystem {
 public:
  LinearSystem() { a_ << -0.5, 2.0, -2.0, -0.5; }
  int size() const override { return 2; }
  void CalcRhs(double, const double* x, double* xdot) override {
    xdot[0] = a_(0, 0) * x[0] + a_(0, 1) * x[1];
    xdot[1] = a_(1, 0) * x[0] + a_(1, 1) * x[1];
  }
  Eigen::Vector2d Exact(double t, const Eigen::Vector2d& x0) const { return (a_ * t).exp() * x0; }

 private:
  Eigen::Matrix2d a_;
};

// x0' = x1, x1' = -omega^2 x0 from (1, 0): x0 = cos(omega t). Zero-crossing
// function g = x0 - level, counted falling only.
class Oscillator final : public OdeSystem {
 public:
  static constexpr double kOmega = 3.0;
  explicit Oscillator(double level = 0.0, int direction = -1)
      : level_(level), direction_(direction) {}
  int size() const override { return 2; }
  void CalcRhs(double, const double* x, double* xdot) override {
    xdot[0] = x[1];
    xdot[1] = -kOmega * kOmega * x[0];
  }
  int num_zero_crossings() const override { return with_crossing_ ? 1 : 0; }
  const int* zero_crossing_directions() const override { return &direction_; }
  void CalcZeroCrossings(double, const double* x, double* g) override { g[0] = x[0] - level_; }
  bool with_crossing_ = false;

 private:
  double level_;
  int direction_;
};

class AdaptiveTest : public ::testing::TestWithParam<Adaptive> {};

TEST_P(AdaptiveTest, MatchesMatrixExponentialWithinTolerance) {
  const Eigen::Vector2d x0(1.0, 0.0);
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    if (tol < GetParam().tightest) continue;
    LinearSystem system;
    std::unique_ptr<ContinuousSolver> solver = MakeSolver(Config(GetParam(), tol), system);
    double x[2] = {x0[0], x0[1]};
    solver->Reset(0.0, x);
    double worst = 0.0;
    for (int k = 1; k <= 50; ++k) {
      const double t = 0.1 * k;
      const Advance a = solver->AdvanceTo(t, x);
      EXPECT_EQ(a.t, t);
      EXPECT_FALSE(a.crossing);
      const Eigen::Vector2d e = system.Exact(t, x0);
      worst = std::max({worst, std::fabs(x[0] - e[0]), std::fabs(x[1] - e[1])});
    }
    // A tolerance-controlled solver's global error is a modest multiple of
    // its tolerance on a non-stiff, well-conditioned problem.
    EXPECT_LT(worst, GetParam().global_factor * tol) << GetParam().name << " tol " << tol;
    RecordProperty("error_at_tol_" + std::to_string(static_cast<int>(-std::log10(tol))),
                   std::to_string(worst));
    EXPECT_GT(solver->stats().steps, 0);
    EXPECT_EQ(solver->stats().restarts, 1);
  }
}

TEST_P(AdaptiveTest, FollowsTheHarmonicOscillatorOverThreePeriods) {
  const double tol = std::max(1e-8, GetParam().tightest);
  Oscillator system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(Config(GetParam(), tol), system);
  double x[2] = {1.0, 0.0};
  solver->Reset(0.0, x);
  const double period = 2.0 * std::numbers::pi / Oscillator::kOmega;
  double worst = 0.0;
  for (int k = 1; k <= 12; ++k) {  // quarter periods
    const double t = 0.25 * period * k;
    solver->AdvanceTo(t, x);
    const double w = Oscillator::kOmega;
    worst = std::max({worst, std::fabs(x[0] - std::cos(w * t)), std::fabs(x[1] + w * std::sin(w * t))});
  }
  // The velocity is omega times the position: the tolerance, scaled.
  EXPECT_LT(worst, GetParam().global_factor * Oscillator::kOmega * tol) << GetParam().name;
  RecordProperty("max_error", std::to_string(worst));
}

TEST_P(AdaptiveTest, LocatesTheFallingCrossingOfACosine) {
  // x0 = cos(3 t) falls through 0.5 at 3 t = pi / 3 (and every 2 pi / 3
  // after, falling); the rising crossings (3 t = 5 pi / 3) are not counted.
  const double level = 0.5;
  Oscillator system(level, /* direction = */ -1);
  system.with_crossing_ = true;
  SolverConfig config = Config(GetParam(), std::max(1e-12, GetParam().tightest));
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(config, system);
  double x[2] = {1.0, 0.0};
  solver->Reset(0.0, x);
  const double w = Oscillator::kOmega;
  std::vector<double> found;
  double t = 0.0;
  while (t < 4.0) {
    const Advance a = solver->AdvanceTo(4.0, x);
    t = a.t;
    if (!a.crossing) break;
    EXPECT_EQ(solver->crossings()[0], -1);
    found.push_back(a.t);
  }
  // Falling at w t = pi / 3 + 2 pi k, within t < 4 (w t < 12): k = 0, 1.
  ASSERT_EQ(found.size(), 2u) << GetParam().name;
  // The root is located on the solver's own solution, so its time is off
  // by that solution's error over the slope of g (|x0'| = 3 sin(pi / 3)
  // = 2.6): 1e-9 at rtol 1e-12 for the first crossing, and 1e-8 a period
  // later, where BDF's error has grown (measured: 5.6e-9).
  const double first = GetParam().tightest <= 1e-10 ? GetParam().root_tolerance : 1e-6;
  for (size_t k = 0; k < found.size(); ++k) {
    const double exact = (std::numbers::pi / 3.0 + 2.0 * std::numbers::pi * k) / w;
    EXPECT_NEAR(found[k], exact, k == 0 ? first : 10.0 * first) << GetParam().name << " crossing " << k;
  }
  EXPECT_EQ(solver->stats().zero_crossings, 2);
  EXPECT_NEAR(x[0], std::cos(w * 4.0), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Solvers, AdaptiveTest, ::testing::ValuesIn(kAdaptive),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace blockflow
