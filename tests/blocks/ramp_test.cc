#include "blockflow/blocks/sources/ramp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::Simulate;

TEST(RampTest, RampHoldsItsInitialOutputUntilItsStartTime) {
  BlockHarness h(std::make_unique<Ramp>("r", std::vector<double>{2.0},
                                        std::vector<double>{1.0}, std::vector<double>{-3.0}));
  for (double t : {0.0, 0.5, 0.999, 1.0}) {
    h.SetTime(t);
    EXPECT_EQ(h.Output("y")[0], -3.0) << t;
  }
}

TEST(RampTest, RampRisesWithItsSlopeFromItsStartTime) {
  BlockHarness h(std::make_unique<Ramp>("r", std::vector<double>{2.0, -0.5},
                                        std::vector<double>{1.0, 0.0},
                                        std::vector<double>{-3.0, 4.0}));
  h.SetTime(2.5);
  EXPECT_DOUBLE_EQ(h.Output("y")[0], -3.0 + 2.0 * 1.5);
  EXPECT_DOUBLE_EQ(h.Output("y")[1], 4.0 - 0.5 * 2.5);
  // Equal steps in time give equal steps in output.
  h.SetTime(3.0);
  const double a = h.Output("y")[0];
  h.SetTime(4.0);
  const double b = h.Output("y")[0];
  EXPECT_DOUBLE_EQ(b - a, 2.0);
}

TEST(RampTest, RampDefaultsStartAtZeroWithSlopeOne) {
  auto log = Simulate(R"(
file_format: 1
t_end: 1
log_dt: 0.25
blocks:
  r: {type: ramp}
log: [r.y]
)");
  const std::vector<double> y = Column(*log, "r.y[0]");
  ASSERT_EQ(y.size(), 5u);
  for (size_t k = 0; k < y.size(); ++k) EXPECT_DOUBLE_EQ(y[k], log->times()[k]);
}

TEST(RampTest, RampEqualsTheIntegralOfAStepOfTheSameSize) {
  // The step's mode switches at t = 1, a major step: the solver's stages
  // at the end of [0.9, 1] still see the value before it (without the mode,
  // ode45 put 3e-6 into the integral there).
  auto log = Simulate(R"(
file_format: 1
t_end: 3
log_dt: 0.1
blocks:
  s:   {type: step, time: 1, final: 2}
  int: {type: integrator, initial: 0.5}
  r:   {type: ramp, slope: 2, start_time: 1, initial_output: 0.5}
connections:
  - s.y -> int.u
log: [int.y, r.y]
)");
  const std::vector<double> integral = Column(*log, "int.y[0]");
  const std::vector<double> ramp = Column(*log, "r.y[0]");
  for (size_t k = 0; k < ramp.size(); ++k) {
    const double t = log->times()[k];
    EXPECT_NEAR(ramp[k], 0.5 + 2.0 * std::max(0.0, t - 1.0), 1e-12);
    EXPECT_NEAR(integral[k], ramp[k], 1e-9) << t;
  }
}

}  // namespace
}  // namespace blockflow
