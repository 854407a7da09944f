#include "blockflow/blocks/discrete/zoh.h"

#include <gtest/gtest.h>

#include <cmath>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;

TEST(ZohTest, ZohOutputIsItsInputAtAHit) {
  BlockHarness h(std::make_unique<Zoh>("hold", 2, SampleTime::Discrete(0.1)));
  h.SetInput("u", {3.0, -4.0});
  EXPECT_EQ(h.Output("y"), (std::vector<double>{3.0, -4.0}));
  EXPECT_EQ(h.block().output(0).feedthrough, std::vector<int>{0});
  EXPECT_EQ(h.block().sample_time(), SampleTime::Discrete(0.1));
}

// The index of the last hit of (period, offset) at or before t, or -1.
long LastHit(double t, double period, double offset) {
  return static_cast<long>(std::floor((t - offset) / period + 1e-9));
}

TEST(ZohTest, ZohHoldsItsSampleBetweenHitsInAMixedRateDiagram) {
  // A continuous ramp y = t sampled by two holds of different rates, one
  // with an offset; logged every 10 ms, between the hits as well.
  auto log = Simulate(R"(
file_format: 1
t_end: 1
log_dt: 0.01
blocks:
  ramp: {type: ramp, slope: 1}
  fast: {type: zoh, sample_time: 0.1}
  slow: {type: zoh, sample_time: [0.25, 0.05]}
connections:
  - ramp.y -> fast.u
  - ramp.y -> slow.u
log: [ramp.y, fast.y, slow.y]
)");
  const std::vector<double> t = log->times();
  const std::vector<double> ramp = Column(*log, "ramp.y[0]");
  const std::vector<double> fast = Column(*log, "fast.y[0]");
  const std::vector<double> slow = Column(*log, "slow.y[0]");
  ASSERT_GE(t.size(), 101u);
  int between = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(ramp[k], t[k], 1e-12);
    const long kf = LastHit(t[k], 0.1, 0.0);
    EXPECT_NEAR(fast[k], kf * 0.1, 1e-12) << "t = " << t[k];
    const long ks = LastHit(t[k], 0.25, 0.05);
    // Before its first hit, a hold keeps what it computed at t = 0.
    EXPECT_NEAR(slow[k], ks < 0 ? 0.0 : 0.05 + ks * 0.25, 1e-12) << "t = " << t[k];
    if (std::fabs(fast[k] - t[k]) > 1e-3) ++between;
  }
  EXPECT_GT(between, 50);  // most rows lie between hits, where the hold differs
}

TEST(ZohTest, ZohNeedsASamplePeriod) {
  InputError missing = LoadError(R"(
file_format: 1
blocks:
  a:    {type: constant, value: 1}
  hold: {type: zoh}
connections:
  - a.y -> hold.u
)");
  FindDiagnostic(missing, ErrorKind::kMissingParameter);
  InputError continuous = LoadError(R"(
file_format: 1
blocks:
  a:    {type: constant, value: 1}
  hold: {type: zoh, sample_time: continuous}
connections:
  - a.y -> hold.u
)");
  FindDiagnostic(continuous, ErrorKind::kSampleTime);
}

}  // namespace
}  // namespace blockflow
