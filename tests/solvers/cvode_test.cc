// CVODE through the ContinuousSolver interface, against the analytic
// solution of a linear ODE x' = A x, x(t) = e^{A t} x0 (Eigen's matrix
// exponential, an independent computation).
#include "blockflow/solvers/cvode_integrator.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "blockflow/solvers/ode_system.h"
#include "blockflow/solvers/solver_config.h"

namespace blockflow {
namespace {

// x' = A x with A = [[-0.5, 2], [-2, -0.5]]: eigenvalues -0.5 +- 2i, a
// decaying rotation, so the solver has to follow an oscillation.
class LinearSystem final : public OdeSystem {
 public:
  LinearSystem() { a_ << -0.5, 2.0, -2.0, -0.5; }
  int size() const override { return 2; }
  void CalcRhs(double t, const double* x, double* xdot) override {
    max_time_ = std::max(max_time_, t);
    ++calls_;
    xdot[0] = a_(0, 0) * x[0] + a_(0, 1) * x[1];
    xdot[1] = a_(1, 0) * x[0] + a_(1, 1) * x[1];
  }
  Eigen::Vector2d Exact(double t, const Eigen::Vector2d& x0) const {
    return (a_ * t).exp() * x0;
  }
  double max_time_ = -1.0;
  long calls_ = 0;

 private:
  Eigen::Matrix2d a_;
};

const Eigen::Vector2d kX0(1.0, 0.0);

struct Variant {
  const char* name;
  SolverConfig::Method method;
  SolverConfig::Iteration iteration;
};
void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

const Variant kVariants[] = {
    {"BdfNewton", SolverConfig::Method::kBdf, SolverConfig::Iteration::kNewton},
    {"AdamsNewton", SolverConfig::Method::kAdams, SolverConfig::Iteration::kNewton},
    {"AdamsFixedPoint", SolverConfig::Method::kAdams, SolverConfig::Iteration::kFixedPoint},
};

SolverConfig Config(const Variant& v, double tol) {
  SolverConfig c;
  c.type = SolverConfig::Type::kCvode;
  c.method = v.method;
  c.iteration = v.iteration;
  c.rtol = tol;
  c.atol = tol;
  return c;
}

// The largest error over t = 0.1, 0.2, ..., 5 (times from integers).
double MaxError(ContinuousSolver& solver, LinearSystem& system) {
  double x[2] = {kX0[0], kX0[1]};
  solver.Reset(0.0, x);
  double worst = 0.0;
  for (int k = 1; k <= 50; ++k) {
    const double t = 0.1 * k;
    solver.AdvanceTo(t, x);
    const Eigen::Vector2d e = system.Exact(t, kX0);
    worst = std::max({worst, std::fabs(x[0] - e[0]), std::fabs(x[1] - e[1])});
  }
  return worst;
}

class CvodeVariantTest : public ::testing::TestWithParam<Variant> {};

TEST_P(CvodeVariantTest, MatchesMatrixExponentialWithinTolerance) {
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    LinearSystem system;
    std::unique_ptr<ContinuousSolver> solver = MakeSolver(Config(GetParam(), tol), system);
    const double err = MaxError(*solver, system);
    // The global error of a tolerance-controlled solver is a modest multiple
    // of the tolerance on a non-stiff, well-conditioned problem.
    EXPECT_LT(err, 100.0 * tol) << GetParam().name << " tol " << tol;
    char key[32], value[32];
    std::snprintf(key, sizeof key, "error_at_tol_%.0e", tol);
    std::snprintf(value, sizeof value, "%.3g", err);
    RecordProperty(key, value);
    EXPECT_GT(solver->stats().steps, 0);
  }
}

TEST_P(CvodeVariantTest, ErrorScalesWithTolerance) {
  LinearSystem loose_system, tight_system;
  auto loose = MakeSolver(Config(GetParam(), 1e-5), loose_system);
  auto tight = MakeSolver(Config(GetParam(), 1e-9), tight_system);
  const double loose_err = MaxError(*loose, loose_system);
  const double tight_err = MaxError(*tight, tight_system);
  // Four decades of tolerance must buy at least two decades of accuracy
  // (tolerance proportionality), and cost more steps.
  EXPECT_LT(tight_err, loose_err / 100.0) << GetParam().name;
  EXPECT_GT(tight->stats().steps, loose->stats().steps);
}

INSTANTIATE_TEST_SUITE_P(Methods, CvodeVariantTest, ::testing::ValuesIn(kVariants),
                         [](const auto& info) { return std::string(info.param.name); });

// x' = 1 for t <= t_stop; an evaluation past the stop time throws, so
// AdvanceTo fails if CVODE ever steps beyond it and interpolates back.
class GuardedRamp final : public OdeSystem {
 public:
  int size() const override { return 1; }
  void CalcRhs(double t, const double*, double* xdot) override {
    if (t > stop_) throw std::logic_error("evaluated past the stop time");
    xdot[0] = 1.0;
  }
  double stop_ = 0.0;
};

TEST(CvodeIntegratorTest, AdvanceToLandsExactlyOnTheStopTimeWithoutSteppingPast) {
  GuardedRamp system;
  SolverConfig config;
  CvodeIntegrator cvode(system, config);
  double x = 0.0;
  cvode.Reset(0.0, &x);
  // Uneven stop times, every one computed from an integer.
  for (int k = 1; k <= 40; ++k) {
    system.stop_ = 0.037 * k;
    ASSERT_NO_THROW(cvode.AdvanceTo(system.stop_, &x)) << "k = " << k;
    // x = t exactly up to rounding: BDF integrates a constant exactly.
    EXPECT_NEAR(x, system.stop_, 1e-12) << "k = " << k;
  }
}

TEST(CvodeIntegratorTest, AdvanceToMatchesExactSolutionAtEveryStop) {
  LinearSystem system;
  SolverConfig config;
  config.rtol = 1e-10;
  config.atol = 1e-12;
  CvodeIntegrator cvode(system, config);
  double x[2] = {kX0[0], kX0[1]};
  cvode.Reset(0.0, x);
  for (double t : {1e-3, 0.3, 0.30001, 1.7, 2.0, 4.25}) {
    cvode.AdvanceTo(t, x);
    EXPECT_LE(system.max_time_, t);
    const Eigen::Vector2d e = system.Exact(t, kX0);
    EXPECT_NEAR(x[0], e[0], 1e-8) << "t = " << t;
    EXPECT_NEAR(x[1], e[1], 1e-8) << "t = " << t;
  }
}

TEST(CvodeIntegratorTest, ResetRestartsFromTheGivenTimeAndState) {
  LinearSystem system;
  SolverConfig config;
  config.rtol = 1e-10;
  config.atol = 1e-12;
  CvodeIntegrator cvode(system, config);
  double x[2] = {kX0[0], kX0[1]};
  cvode.Reset(0.0, x);
  cvode.AdvanceTo(3.0, x);
  const double first[2] = {x[0], x[1]};

  // Back to t = 0: the same run again, bit for bit (nothing of the first
  // run survives a restart).
  x[0] = kX0[0];
  x[1] = kX0[1];
  cvode.Reset(0.0, x);
  cvode.AdvanceTo(3.0, x);
  EXPECT_EQ(x[0], first[0]);
  EXPECT_EQ(x[1], first[1]);

  // A restart at another time from another state: the solution from there.
  const Eigen::Vector2d y0(-0.25, 2.0);
  x[0] = y0[0];
  x[1] = y0[1];
  cvode.Reset(10.0, x);
  cvode.AdvanceTo(11.5, x);
  const Eigen::Vector2d e = system.Exact(1.5, y0);
  EXPECT_NEAR(x[0], e[0], 1e-8);
  EXPECT_NEAR(x[1], e[1], 1e-8);
  EXPECT_EQ(cvode.stats().restarts, 3);
}

TEST(CvodeIntegratorTest, AdvanceToBeforeResetIsASolverError) {
  LinearSystem system;
  CvodeIntegrator cvode(system, SolverConfig{});
  double x[2] = {0.0, 0.0};
  EXPECT_THROW(cvode.AdvanceTo(1.0, x), SolverError);
}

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

TEST(CvodeIntegratorTest, ExceptionFromRhsPropagatesUnchanged) {
  for (const Variant& v : kVariants) {
    ThrowingSystem<std::domain_error> system(0.5);
    CvodeIntegrator cvode(system, Config(v, 1e-6));
    double x = 1.0;
    cvode.Reset(0.0, &x);
    try {
      cvode.AdvanceTo(2.0, &x);
      ADD_FAILURE() << v.name << ": no exception";
    } catch (const std::domain_error& e) {
      EXPECT_STREQ(e.what(), "rhs broke at the chosen time") << v.name;
    } catch (const std::exception& e) {
      ADD_FAILURE() << v.name << ": wrong exception type: " << e.what();
    }
    // The run stops at the first failure: the system is not evaluated again
    // (a fixed-point solver must not treat it as a convergence failure and
    // retry).
    EXPECT_EQ(system.throws_, 1) << v.name;
  }
}

TEST(CvodeIntegratorTest, ExceptionOnTheVeryFirstEvaluationPropagatesUnchanged) {
  ThrowingSystem<std::out_of_range> system(-1.0);
  CvodeIntegrator cvode(system, SolverConfig{});
  double x = 1.0;
  cvode.Reset(0.0, &x);
  EXPECT_THROW(
      {
        try {
          cvode.AdvanceTo(1.0, &x);
        } catch (const std::out_of_range& e) {
          EXPECT_STREQ(e.what(), "rhs broke at the chosen time");
          throw;
        }
      },
      std::out_of_range);
}

TEST(CvodeIntegratorTest, PersistentRecoverableErrorIsASolverError) {
  for (const Variant& v : kVariants) {
    for (double from : {-1.0, 0.5}) {
      ThrowingSystem<RecoverableRhsError> system(from);
      // Steps below t = 0.5 succeed, so CVODE creeps towards it with ever
      // smaller steps until max_num_steps; keep that short.
      SolverConfig config = Config(v, 1e-6);
      config.max_num_steps = 2000;
      CvodeIntegrator cvode(system, config);
      double x = 1.0;
      cvode.Reset(0.0, &x);
      try {
        cvode.AdvanceTo(2.0, &x);
        ADD_FAILURE() << v.name << ": no exception";
      } catch (const SolverError& e) {
        // CVODE retried smaller steps and gave up near where the rhs broke.
        EXPECT_GE(e.time(), 0.0) << v.name;
        EXPECT_LE(e.time(), std::max(from, 0.0) + 1e-6) << v.name;
        EXPECT_NE(std::string(e.what()).find("CVode failed"), std::string::npos)
            << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << v.name << " from " << from
                      << ": not a SolverError: " << e.what();
      }
    }
  }
}

TEST(CvodeIntegratorTest, OneRecoverableErrorIsRetriedAndTheRunSucceeds) {
  // The first evaluation at a trial time past 0.2 fails once; CVODE must
  // retry with a smaller step and still reach the exact solution e^{-t}.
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
  SolverConfig config;
  config.rtol = 1e-10;
  config.atol = 1e-12;
  CvodeIntegrator cvode(system, config);
  double x = 1.0;
  cvode.Reset(0.0, &x);
  ASSERT_NO_THROW(cvode.AdvanceTo(1.0, &x));
  EXPECT_TRUE(system.failed_);
  EXPECT_NEAR(x, std::exp(-1.0), 1e-8);
}

static_assert(std::is_nothrow_move_constructible_v<CvodeIntegrator>);
static_assert(std::is_nothrow_move_assignable_v<CvodeIntegrator>);
static_assert(!std::is_copy_constructible_v<CvodeIntegrator>);
static_assert(!std::is_copy_assignable_v<CvodeIntegrator>);

TEST(CvodeIntegratorTest, MovedIntegratorKeepsIntegrating) {
  LinearSystem system;
  SolverConfig config;
  config.rtol = 1e-10;
  config.atol = 1e-12;
  CvodeIntegrator original(system, config);
  double x[2] = {kX0[0], kX0[1]};
  original.Reset(0.0, x);
  original.AdvanceTo(1.0, x);

  CvodeIntegrator moved(std::move(original));
  moved.AdvanceTo(2.5, x);
  Eigen::Vector2d e = system.Exact(2.5, kX0);
  EXPECT_NEAR(x[0], e[0], 1e-8);
  EXPECT_NEAR(x[1], e[1], 1e-8);

  // Move assignment over a live integrator frees the old one and keeps the
  // moved-in state, callbacks included (an exception still comes through).
  LinearSystem other_system;
  CvodeIntegrator assigned(other_system, config);
  assigned = std::move(moved);
  assigned.AdvanceTo(4.0, x);
  e = system.Exact(4.0, kX0);
  EXPECT_NEAR(x[0], e[0], 1e-8);
  EXPECT_NEAR(x[1], e[1], 1e-8);
  EXPECT_EQ(other_system.calls_, 0);
  assigned.Reset(0.0, kX0.data());
  assigned.AdvanceTo(1.0, x);
  e = system.Exact(1.0, kX0);
  EXPECT_NEAR(x[0], e[0], 1e-8);

  // A moved integrator's error path still reaches its own callback state.
  ThrowingSystem<std::domain_error> bad(0.1);
  CvodeIntegrator thrower(bad, config);
  CvodeIntegrator thrower_moved(std::move(thrower));
  double y = 1.0;
  thrower_moved.Reset(0.0, &y);
  EXPECT_THROW(thrower_moved.AdvanceTo(1.0, &y), std::domain_error);
}

TEST(CvodeIntegratorTest, MakeSolverRejectsInvalidTolerances) {
  LinearSystem system;
  SolverConfig config;
  config.rtol = 0.0;
  EXPECT_THROW(MakeSolver(config, system), std::invalid_argument);
  config.rtol = 1e-6;
  config.atol = -1.0;
  EXPECT_THROW(MakeSolver(config, system), std::invalid_argument);
}

}  // namespace
}  // namespace blockflow
