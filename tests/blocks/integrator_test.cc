#include "blockflow/blocks/continuous/integrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::unique_ptr<Integrator> Limited(double initial, double lower, double upper) {
  return std::make_unique<Integrator>("int", std::vector<double>{initial},
                                      std::vector<double>{lower}, std::vector<double>{upper});
}

TEST(IntegratorTest, IntegratorDerivativeIsItsInput) {
  BlockHarness h(std::make_unique<Integrator>("int", std::vector<double>{0.0, 0.0},
                                              std::vector<double>{-kInf, -kInf},
                                              std::vector<double>{kInf, kInf}));
  h.SetInput("u", {2.5, -1.0});
  EXPECT_EQ(h.Derivatives(), (std::vector<double>{2.5, -1.0}));
}

TEST(IntegratorTest, IntegratorStartsAtItsInitialValueAndOutputsItsState) {
  BlockHarness h(std::make_unique<Integrator>("int", std::vector<double>{1.5, -3.0},
                                              std::vector<double>{-kInf, -kInf},
                                              std::vector<double>{kInf, kInf}));
  EXPECT_EQ(h.ContinuousState(), (std::vector<double>{1.5, -3.0}));
  EXPECT_EQ(h.Output("y"), (std::vector<double>{1.5, -3.0}));
  h.SetContinuousState({0.25, 4.0});
  EXPECT_EQ(h.Output("y"), (std::vector<double>{0.25, 4.0}));
}

TEST(IntegratorTest, IntegratorHasNoDirectFeedthrough) {
  Integrator i("int", {0.0}, {-kInf}, {kInf});
  EXPECT_TRUE(i.output(0).feedthrough.empty());
  EXPECT_TRUE(i.sample_time().is_continuous());
  EXPECT_EQ(i.num_continuous_states(), 1);
}

TEST(IntegratorTest, IntegratorAtALimitStopsOnlyWhileTheInputPushesOutward) {
  BlockHarness h(Limited(0.0, -1.0, 2.0));
  h.SetContinuousState({2.0});
  h.SetInput("u", {3.0});
  EXPECT_EQ(h.Derivatives()[0], 0.0);
  h.SetInput("u", {-3.0});
  EXPECT_EQ(h.Derivatives()[0], -3.0);
  h.SetContinuousState({-1.0});
  h.SetInput("u", {-0.5});
  EXPECT_EQ(h.Derivatives()[0], 0.0);
  h.SetInput("u", {0.5});
  EXPECT_EQ(h.Derivatives()[0], 0.5);
  h.SetContinuousState({0.5});  // inside: integrates either way
  h.SetInput("u", {-0.5});
  EXPECT_EQ(h.Derivatives()[0], -0.5);
}

TEST(IntegratorTest, IntegratorOutputIsClampedToItsLimits) {
  BlockHarness h(Limited(0.0, -1.0, 2.0));
  h.SetContinuousState({2.0001});
  EXPECT_EQ(h.Output("y")[0], 2.0);
  h.SetContinuousState({-7.0});
  EXPECT_EQ(h.Output("y")[0], -1.0);
}

TEST(IntegratorTest, LimitedIntegratorHoldsAtTheLimitAndLeavesItWhenTheInputReverses) {
  // u = +1 until t = 1, then -1; upper limit 0.5. Exact answer:
  //   y = t (t <= 0.5), 0.5 (0.5 <= t <= 1), 0.5 - (t - 1) (t >= 1).
  auto log = Simulate(R"(
file_format: 1
t_end: 2
blocks:
  u:   {type: step, time: 1, initial: 1, final: -1}
  int: {type: integrator, upper: 0.5}
connections:
  - u.y -> int.u
log: [int.y]
)");
  const std::vector<double> y = Column(*log, "int.y[0]");
  double worst = 0.0;
  for (size_t k = 0; k < y.size(); ++k) {
    const double t = log->times()[k];
    const double exact = t <= 0.5 ? t : t <= 1.0 ? 0.5 : 0.5 - (t - 1.0);
    worst = std::max(worst, std::fabs(y[k] - exact));
    EXPECT_LE(y[k], 0.5);
  }
  // The limit is found without zero-crossing location, so the state may
  // overshoot by at most about one major step (1 ms here) before it holds.
  EXPECT_LT(worst, 2e-3);
  EXPECT_NEAR(y.back(), -0.5, 2e-3);
}

TEST(IntegratorTest, IntegratorRejectsAnInitialValueOutsideItsLimits) {
  InputError e = LoadError(R"(
file_format: 1
blocks:
  u:   {type: constant, value: 1}
  int: {type: integrator, initial: 3, lower: 0, upper: 2}
connections:
  - u.y -> int.u
)");
  const Diagnostic* d = FindDiagnostic(e, ErrorKind::kOutOfRange);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->loc.line, 5);
}

TEST(IntegratorTest, IntegratorRejectsLowerAboveUpper) {
  EXPECT_THROW(Integrator("int", {0.0}, {1.0}, {-1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace blockflow
