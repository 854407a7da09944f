#include "blockflow/blocks/nonlinear/rate_limiter.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;
using V = std::vector<double>;

RateLimiter::Rates Rates(double rising, double falling, double initial) {
  return {V{rising}, V{falling}, V{initial}};
}

TEST(RateLimiterTest, OneSampleMovesAtMostRisingOrFallingTimesThePeriod) {
  // Ts = 0.1, R = 2, F = -3: a step of at most +0.2 or -0.3 from y[k-1].
  BlockHarness h(std::make_unique<RateLimiter>("r", Rates(2.0, -3.0, 0.0), 4,
                                               SampleTime::Discrete(0.1)));
  h.SetDiscreteState({1.0, 1.0, 1.0, 1.0});
  h.SetInput("u", {5.0, -5.0, 1.15, 0.8});
  const V y = h.Output("y");
  EXPECT_DOUBLE_EQ(y[0], 1.2);   // rate 40 > R: 1 + 2 * 0.1
  EXPECT_DOUBLE_EQ(y[1], 0.7);   // rate -60 < F: 1 - 3 * 0.1
  EXPECT_DOUBLE_EQ(y[2], 1.15);  // rate 1.5 within: y = u
  EXPECT_DOUBLE_EQ(y[3], 0.8);   // rate -2 within
  EXPECT_EQ(h.DiscreteUpdate(), y);  // the state is the output
}

TEST(RateLimiterTest, AStepUpFromTheInitialConditionRisesAtTheRisingRate) {
  // u = 1 from t = 0, y[-1] = 0, R = 2, Ts = 0.1: y = 0.2, 0.4, ..., 1.0
  // at t = 0, ..., 0.4 (Simulink's discrete mode: the first sample too is
  // limited against the initial condition), then 1.
  auto log = Simulate(R"(
file_format: 1
t_end: 1
blocks:
  one: {type: constant, value: 1}
  r:   {type: rate_limiter, rising: 2, falling: -4, sample_time: 0.1}
connections:
  - one.y -> r.u
log: [r.y]
)");
  const V y = Column(*log, "r.y[0]");
  ASSERT_EQ(y.size(), 11u);
  const V expected{0.2, 0.4, 0.6, 0.8, 1.0, 1, 1, 1, 1, 1, 1};
  for (size_t k = 0; k < y.size(); ++k) EXPECT_NEAR(y[k], expected[k], 1e-12) << k;
}

TEST(RateLimiterTest, AStepDownFallsAtTheFallingRate) {
  // u steps from 1 to -1 at t = 0.5 (sampled every 0.1), initial = 1,
  // F = -4: 1 until 0.4, then 0.6, 0.2, -0.2, -0.6, -1 at 0.5 ... 0.9.
  auto log = Simulate(R"(
file_format: 1
t_end: 1.2
blocks:
  u: {type: step, time: 0.5, initial: 1, final: -1, sample_time: 0.1}
  r: {type: rate_limiter, rising: 2, falling: -4, initial: 1, sample_time: 0.1}
connections:
  - u.y -> r.u
log: [r.y]
)");
  const V y = Column(*log, "r.y[0]");
  ASSERT_EQ(y.size(), 13u);
  const V expected{1, 1, 1, 1, 1, 0.6, 0.2, -0.2, -0.6, -1, -1, -1, -1};
  for (size_t k = 0; k < y.size(); ++k) EXPECT_NEAR(y[k], expected[k], 1e-12) << k;
}

TEST(RateLimiterTest, ARampFollowsWithinTheLimitsAndIsCutToTheRisingRateAbove) {
  // Channel 0: u = t (slope 1 < R = 2) passes unchanged. Channel 1:
  // u = 3 t (slope 3 > R) becomes y = 2 t, the line of slope R from 0.
  auto log = Simulate(R"(
file_format: 1
t_end: 1
blocks:
  ramp: {type: ramp, slope: [1, 3]}
  r:    {type: rate_limiter, rising: 2, falling: -2, sample_time: 0.1}
connections:
  - ramp.y -> r.u
log: [r.y]
)");
  const V slow = Column(*log, "r.y[0]");
  const V fast = Column(*log, "r.y[1]");
  ASSERT_EQ(slow.size(), 11u);
  for (size_t k = 0; k < slow.size(); ++k) {
    const double t = log->times()[k];
    EXPECT_NEAR(slow[k], t, 1e-12) << t;
    EXPECT_NEAR(fast[k], 2.0 * t, 1e-12) << t;
  }
}

TEST(RateLimiterTest, RefusesARisingFallingRateAndAContinuousSampleTime) {
  EXPECT_THROW(RateLimiter("r", Rates(1.0, 0.5, 0.0), 1, SampleTime::Discrete(0.1)),
               std::invalid_argument);
  EXPECT_THROW(RateLimiter("r", Rates(-1.0, -1.0, 0.0), 1, SampleTime::Discrete(0.1)),
               std::invalid_argument);
  EXPECT_THROW(RateLimiter("r", Rates(1.0, -1.0, 0.0), 1, SampleTime::Continuous()),
               std::invalid_argument);
  InputError e = LoadError(R"(
file_format: 1
blocks:
  one: {type: constant, value: 1}
  r:   {type: rate_limiter, falling: 1, sample_time: 0.1}
connections:
  - one.y -> r.u
)");
  FindDiagnostic(e, ErrorKind::kOutOfRange);
}

}  // namespace
}  // namespace blockflow
