// ArkodeIntegrator (ode45, ode23, ode78, ode23tb) on its own: the stop
// time, restarts and what they cost, failures of the right-hand side, and
// moves. Accuracy against analytic solutions is in adaptive_test.cc.
#include "blockflow/solvers/arkode_integrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "blockflow/solvers/ode_system.h"
#include "blockflow/solvers/solver_config.h"

namespace blockflow {
namespace {

using Type = SolverConfig::Type;

struct Method {
  const char* name;
  Type type;
  SolverConfig::Iteration iteration;
};
void PrintTo(const Method& m, std::ostream* os) { *os << m.name; }

const Method kMethods[] = {
    {"ode45", Type::kOde45, SolverConfig::Iteration::kNewton},
    {"ode23", Type::kOde23, SolverConfig::Iteration::kNewton},
    {"ode78", Type::kOde78, SolverConfig::Iteration::kNewton},
    {"ode23tb", Type::kOde23tb, SolverConfig::Iteration::kNewton},
    {"ode23tb_fixed_point", Type::kOde23tb, SolverConfig::Iteration::kFixedPoint},
};

SolverConfig Config(const Method& m, double tol) {
  SolverConfig c;
  c.type = m.type;
  c.iteration = m.iteration;
  c.rtol = tol;
  c.atol = tol;
  return c;
}

// x0' = x1, x1' = -4 x0 (x0 = cos 2t from (1, 0)), counting evaluations.
class CountingOscillator final : public OdeSystem {
 public:
  int size() const override { return 2; }
  void CalcRhs(double, const double* x, double* xdot) override {
    ++calls_;
    xdot[0] = x[1];
    xdot[1] = -4.0 * x[0];
  }
  long calls_ = 0;
};

// x' = 1; an evaluation past the stop time throws, so AdvanceTo fails if
// ARKODE ever steps beyond it and interpolates back.
class GuardedRamp final : public OdeSystem {
 public:
  int size() const override { return 1; }
  void CalcRhs(double t, const double*, double* xdot) override {
    if (t > stop_) throw std::logic_error("evaluated past the stop time");
    xdot[0] = 1.0;
  }
  double stop_ = 0.0;
};

// Throws `Error` from CalcRhs once t > from (from < 0: at every call).
template <class Error>
class ThrowingSystem final : public OdeSystem {
 public:
  explicit ThrowingSystem(double from) : from_(from) {}
  int size() const override { return 1; }
  void CalcRhs(double t, const double* x, double* xdot) override {
    if (from_ < 0.0 || t > from_) {
      ++throws_;
      throw Error("rhs broke at the chosen time");
    }
    xdot[0] = -x[0];
  }
  long throws_ = 0;

 private:
  double from_;
};

class ArkodeMethodTest : public ::testing::TestWithParam<Method> {};

TEST_P(ArkodeMethodTest, AdvanceToLandsExactlyOnTheStopTimeWithoutSteppingPast) {
  GuardedRamp system;
  ArkodeIntegrator solver(system, Config(GetParam(), 1e-6));
  double x = 0.0;
  solver.Reset(0.0, &x);
  for (int k = 1; k <= 40; ++k) {
    system.stop_ = 0.037 * k;
    // Every fourth interval starts with a restart, as at a sample hit.
    if (k % 4 == 0) solver.Reset(0.037 * (k - 1), &x);
    ASSERT_NO_THROW(solver.AdvanceTo(system.stop_, &x)) << GetParam().name << " k = " << k;
    // Runge-Kutta methods integrate a constant exactly.
    EXPECT_NEAR(x, system.stop_, 1e-12) << "k = " << k;
  }
}

TEST_P(ArkodeMethodTest, ResetRestartsFromTheGivenTimeAndState) {
  CountingOscillator system;
  ArkodeIntegrator solver(system, Config(GetParam(), 1e-9));
  double x[2] = {1.0, 0.0};
  solver.Reset(0.0, x);
  solver.AdvanceTo(1.0, x);
  // From another state at another time: the solution from there,
  // x0 = a cos 2s + (b / 2) sin 2s with s = t - 10.
  const double a = -0.25, b = 2.0;
  x[0] = a;
  x[1] = b;
  solver.Reset(10.0, x);
  solver.AdvanceTo(11.5, x);
  EXPECT_NEAR(x[0], a * std::cos(3.0) + 0.5 * b * std::sin(3.0), 1e-6) << GetParam().name;
  EXPECT_NEAR(x[1], -2.0 * a * std::sin(3.0) + b * std::cos(3.0), 1e-6) << GetParam().name;
  EXPECT_EQ(solver.stats().restarts, 2);
  // ARKODE's counters survive ERKStepReset/ARKStepReset: the evaluations
  // add up to what the system saw.
  EXPECT_EQ(solver.stats().rhs_evaluations, system.calls_) << GetParam().name;
}

TEST_P(ArkodeMethodTest, ExceptionFromRhsPropagatesUnchangedAndStopsEvaluating) {
  ThrowingSystem<std::domain_error> system(0.5);
  ArkodeIntegrator solver(system, Config(GetParam(), 1e-6));
  double x = 1.0;
  solver.Reset(0.0, &x);
  try {
    solver.AdvanceTo(2.0, &x);
    ADD_FAILURE() << GetParam().name << ": no exception";
  } catch (const std::domain_error& e) {
    EXPECT_STREQ(e.what(), "rhs broke at the chosen time");
  } catch (const std::exception& e) {
    ADD_FAILURE() << GetParam().name << ": wrong exception type: " << e.what();
  }
  EXPECT_EQ(system.throws_, 1) << GetParam().name;
}

TEST_P(ArkodeMethodTest, ExceptionOnTheVeryFirstEvaluationPropagatesUnchanged) {
  ThrowingSystem<std::out_of_range> system(-1.0);
  ArkodeIntegrator solver(system, Config(GetParam(), 1e-6));
  double x = 1.0;
  solver.Reset(0.0, &x);
  EXPECT_THROW(solver.AdvanceTo(1.0, &x), std::out_of_range) << GetParam().name;
}

TEST_P(ArkodeMethodTest, PersistentRecoverableErrorIsASolverError) {
  for (double from : {-1.0, 0.5}) {
    ThrowingSystem<RecoverableRhsError> system(from);
    SolverConfig config = Config(GetParam(), 1e-6);
    config.max_num_steps = 2000;
    ArkodeIntegrator solver(system, config);
    double x = 1.0;
    solver.Reset(0.0, &x);
    try {
      solver.AdvanceTo(2.0, &x);
      ADD_FAILURE() << GetParam().name << ": no exception";
    } catch (const SolverError& e) {
      // ARKODE retried smaller steps and gave up near where the rhs broke.
      EXPECT_GE(e.time(), 0.0) << GetParam().name;
      EXPECT_LE(e.time(), std::max(from, 0.0) + 1e-6) << GetParam().name;
      EXPECT_NE(std::string(e.what()).find("StepEvolve failed"), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << GetParam().name << " from " << from << ": not a SolverError: " << e.what();
    }
  }
}

TEST_P(ArkodeMethodTest, OneRecoverableErrorIsRetriedAndTheRunSucceeds) {
  class Flaky final : public OdeSystem {
   public:
    int size() const override { return 1; }
    void CalcRhs(double t, const double* x, double* xdot) override {
      if (!failed_ && t > 0.2) {
        failed_ = true;
        throw RecoverableRhsError("transient");
      }
      xdot[0] = -x[0];
    }
    bool failed_ = false;
  } system;
  ArkodeIntegrator solver(system, Config(GetParam(), 1e-9));
  double x = 1.0;
  solver.Reset(0.0, &x);
  ASSERT_NO_THROW(solver.AdvanceTo(1.0, &x)) << GetParam().name;
  EXPECT_TRUE(system.failed_);
  EXPECT_NEAR(x, std::exp(-1.0), 1e-6) << GetParam().name;
}

TEST_P(ArkodeMethodTest, TooManyStepsIsASolverErrorNamingTheCall) {
  CountingOscillator system;
  SolverConfig config = Config(GetParam(), 1e-10);
  config.max_num_steps = 5;
  ArkodeIntegrator solver(system, config);
  double x[2] = {1.0, 0.0};
  solver.Reset(0.0, x);
  try {
    solver.AdvanceTo(100.0, x);
    ADD_FAILURE() << "no exception";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("ARK_TOO_MUCH_WORK"), std::string::npos) << e.what();
    EXPECT_GT(e.time(), 0.0);
    EXPECT_LT(e.time(), 100.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, ArkodeMethodTest, ::testing::ValuesIn(kMethods),
                         [](const auto& info) { return std::string(info.param.name); });

// What a restart costs: the same 50 Hz run over 10 s (500 intervals), once
// without restarts and once restarted at every hit from the state reached
// (as the engine does when a held input changed); the difference in
// right-hand-side evaluations, per restart.
long EvaluationsOverTenSeconds(const SolverConfig& config, bool restart_at_every_hit,
                               SolverStats* stats, double accuracy) {
  CountingOscillator system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(config, system);
  double x[2] = {1.0, 0.0};
  solver->Reset(0.0, x);
  for (int k = 1; k <= 500; ++k) {
    if (restart_at_every_hit && k > 1) solver->Reset(0.02 * (k - 1), x);
    solver->AdvanceTo(0.02 * k, x);
  }
  EXPECT_NEAR(x[0], std::cos(20.0), accuracy);
  *stats = solver->stats();
  EXPECT_EQ(stats->rhs_evaluations, system.calls_);
  return system.calls_;
}

double EvaluationsPerRestart(const SolverConfig& config, double accuracy) {
  SolverStats once, every;
  const long plain = EvaluationsOverTenSeconds(config, false, &once, accuracy);
  const long restarted = EvaluationsOverTenSeconds(config, true, &every, accuracy);
  EXPECT_EQ(every.restarts, 500);
  std::printf("%ld evaluations without restarts, %ld with 499\n", plain, restarted);
  return static_cast<double>(restarted - plain) / 499.0;
}

TEST(ArkodeRestartTest, AnExplicitRestartCostsAboutOneEvaluation) {
  // After a restart an explicit method must evaluate f(t0, x0) anew (the
  // held input may have changed, so the last stage of the step before,
  // which Dormand-Prince and Bogacki-Shampine reuse as the next first
  // stage, is stale): one evaluation is the least a restart can cost.
  // ERKStepReset (SUNDIALS 6.4) keeps the step size, so there is no
  // initial-step estimate to avoid. Measured at rtol 1e-8, 500 intervals,
  // evaluations without restarts / with 499:
  //   ode45 4059 / 4558 (1.00 a restart), ode78 8698 / 9197 (1.00), with
  //   or without the planned step passed as the first;
  //   ode23 15616 / 16115 (1.00) without it, 15616 / 12947 (-5.35) with it:
  //   a fresh start from the planned step lands on the hits more cheaply
  //   than the controller's history does.
  // The bound leaves room for a rejected first step now and then.
  for (const Method& m : kMethods) {
    if (m.type == Type::kOde23tb) continue;
    const double cost = EvaluationsPerRestart(Config(m, 1e-8), 1e-5);
    std::printf("%s: %.2f evaluations a restart\n", m.name, cost);
    RecordProperty(std::string(m.name) + "_evaluations_per_restart", std::to_string(cost));
    EXPECT_LE(cost, 2.0) << m.name;
  }
}

TEST(ArkodeRestartTest, AnImplicitRestartCostsAFewEvaluations) {
  // ode23tb: its first stage is explicit (f(t0, x0) anew, as above), and
  // the Newton matrix may be re-made after a restart. Measured at rtol
  // 1e-6, evaluations without restarts / with 499: Newton 12269 / 12655
  // (0.77 a restart; 2.57 without the planned step as the first), fixed
  // point 15120 / 14521 (-1.20; 1.00 without).
  for (const Method& m : kMethods) {
    if (m.type != Type::kOde23tb) continue;
    // Order 2 at rtol 1e-6 over 10 s: some 1e-4 of global error.
    const double cost = EvaluationsPerRestart(Config(m, 1e-6), 1e-3);
    std::printf("%s: %.2f evaluations a restart\n", m.name, cost);
    RecordProperty(std::string(m.name) + "_evaluations_per_restart", std::to_string(cost));
    EXPECT_LE(cost, 10.0) << m.name;
  }
}

static_assert(std::is_nothrow_move_constructible_v<ArkodeIntegrator>);
static_assert(std::is_nothrow_move_assignable_v<ArkodeIntegrator>);
static_assert(!std::is_copy_constructible_v<ArkodeIntegrator>);
static_assert(!std::is_copy_assignable_v<ArkodeIntegrator>);

TEST(ArkodeIntegratorTest, MovedIntegratorKeepsIntegrating) {
  CountingOscillator system;
  SolverConfig config = Config(kMethods[0], 1e-10);
  ArkodeIntegrator original(system, config);
  double x[2] = {1.0, 0.0};
  original.Reset(0.0, x);
  original.AdvanceTo(1.0, x);
  ArkodeIntegrator moved(std::move(original));
  moved.AdvanceTo(2.5, x);
  EXPECT_NEAR(x[0], std::cos(5.0), 1e-8);

  CountingOscillator other;
  ArkodeIntegrator assigned(other, Config(kMethods[3], 1e-6));
  assigned = std::move(moved);
  assigned.AdvanceTo(4.0, x);
  EXPECT_NEAR(x[0], std::cos(8.0), 1e-8);
  EXPECT_EQ(other.calls_, 0);

  ThrowingSystem<std::domain_error> bad(0.1);
  ArkodeIntegrator thrower(bad, config);
  ArkodeIntegrator thrower_moved(std::move(thrower));
  double y = 1.0;
  thrower_moved.Reset(0.0, &y);
  EXPECT_THROW(thrower_moved.AdvanceTo(1.0, &y), std::domain_error);
}

TEST(ArkodeIntegratorTest, AdvanceToBeforeResetIsASolverError) {
  CountingOscillator system;
  ArkodeIntegrator solver(system, Config(kMethods[0], 1e-6));
  double x[2] = {0.0, 0.0};
  EXPECT_THROW(solver.AdvanceTo(1.0, x), SolverError);
}

TEST(ArkodeIntegratorTest, RejectsATypeThatIsNotARungeKuttaMethodOfArkode) {
  CountingOscillator system;
  SolverConfig config;
  config.type = Type::kOde15s;
  EXPECT_THROW(ArkodeIntegrator(system, config), std::invalid_argument);
}

TEST(ArkodeIntegratorTest, ImplicitNewtonCountsJacobiansAndFixedPointNone) {
  for (const Method& m : {kMethods[3], kMethods[4]}) {
    CountingOscillator system;
    ArkodeIntegrator solver(system, Config(m, 1e-6));
    double x[2] = {1.0, 0.0};
    solver.Reset(0.0, x);
    solver.AdvanceTo(2.0, x);
    const SolverStats s = solver.stats();
    if (m.iteration == SolverConfig::Iteration::kNewton)
      EXPECT_GT(s.jacobian_evaluations, 0) << m.name;
    else
      EXPECT_EQ(s.jacobian_evaluations, 0) << m.name;
    EXPECT_EQ(s.rhs_evaluations, system.calls_) << m.name;
    EXPECT_GT(s.steps, 0);
  }
}

}  // namespace
}  // namespace blockflow
