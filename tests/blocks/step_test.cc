#include "blockflow/blocks/sources/step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::Simulate;

std::unique_ptr<Step> MakeStep(std::vector<double> time, std::vector<double> initial,
                               std::vector<double> final_value) {
  return std::make_unique<Step>("ref", std::move(time), std::move(initial),
                                std::move(final_value));
}

TEST(StepTest, StepAtTimeZeroHasItsFinalValueAtTimeZero) {
  BlockHarness h(MakeStep({0.0}, {-1.0}, {3.0}));
  h.SetTime(0.0);
  EXPECT_EQ(h.Output("y")[0], 3.0);
}

TEST(StepTest, ItsCrossingsAreSpentOnceEveryStepTimeIsBehind) {
  BlockHarness h(MakeStep({0.5, 1.0}, {0.0, 0.0}, {1.0, 1.0}));
  const auto spent = [&](double t) {
    h.SetTime(t);
    return h.block().ZeroCrossingsSpent(h.context().ViewOf(0));
  };
  EXPECT_FALSE(spent(0.0));
  EXPECT_FALSE(spent(0.7));          // the second step is ahead
  EXPECT_FALSE(spent(1.0));          // at it
  EXPECT_FALSE(spent(1.0 + 1e-14));  // the same hit
  EXPECT_TRUE(spent(1.001));
}

TEST(StepTest, StepAtTimeZeroIsLoggedWithItsFinalValueInTheFirstRow) {
  auto log = Simulate(R"(
file_format: 1
t_end: 0.1
blocks:
  ref: {type: step, time: 0, initial: 0, final: ["57 deg", "-86 deg"]}
log: [ref.y]
)");
  ASSERT_GT(log->num_rows(), 0u);
  EXPECT_EQ(log->times()[0], 0.0);
  EXPECT_NEAR(log->value(0, 0), 57.0 * std::acos(-1.0) / 180.0, 1e-15);
  EXPECT_NEAR(log->value(0, 1), -86.0 * std::acos(-1.0) / 180.0, 1e-15);
}

TEST(StepTest, StepSwitchesAtItsTimePerChannel) {
  BlockHarness h(MakeStep({1.0, 2.0}, {0.0, 5.0}, {1.0, -5.0}));
  h.SetTime(0.999);
  EXPECT_EQ(h.Output("y"), (std::vector<double>{0.0, 5.0}));
  h.SetTime(1.0);
  EXPECT_EQ(h.Output("y"), (std::vector<double>{1.0, 5.0}));
  h.SetTime(1.999);
  EXPECT_EQ(h.Output("y"), (std::vector<double>{1.0, 5.0}));
  h.SetTime(2.0);
  EXPECT_EQ(h.Output("y"), (std::vector<double>{1.0, -5.0}));
}

TEST(StepTest, StepTimeWithinCoincidenceToleranceCountsAsReached) {
  // docs/semantics.md: times within 1e-12 * max(1, |t|) are one major step.
  BlockHarness h(MakeStep({0.3}, {0.0}, {1.0}));
  h.SetTime(0.1 + 0.2);  // 0.30000000000000004
  EXPECT_EQ(h.Output("y")[0], 1.0);
  h.SetTime(0.3 - 1e-13);
  EXPECT_EQ(h.Output("y")[0], 1.0);
  h.SetTime(0.3 - 1e-9);
  EXPECT_EQ(h.Output("y")[0], 0.0);
}

TEST(StepTest, StepDerivativesAreZeroAtEveryTime) {
  BlockHarness h(MakeStep({1.0}, {2.0}, {7.0}));
  for (double t : {0.0, 0.5, 1.0, 3.0}) {
    h.SetTime(t);
    EXPECT_EQ(h.Output("ydot")[0], 0.0);
    EXPECT_EQ(h.Output("yddot")[0], 0.0);
  }
}

TEST(StepTest, StepIntegratedIsARampFromTheStepTime) {
  auto log = Simulate(R"(
file_format: 1
t_end: 3
blocks:
  ref: {type: step, time: 1, initial: 0, final: 2}
  int: {type: integrator}
connections:
  - ref.y -> int.u
log: [int.y]
)");
  const std::vector<double> y = Column(*log, "int.y[0]");
  for (size_t k = 0; k < y.size(); ++k)
    EXPECT_NEAR(y[k], 2.0 * std::max(0.0, log->times()[k] - 1.0), 1e-6) << log->times()[k];
}

TEST(StepTest, SampledStepChangesOnlyAtItsHits) {
  // Sampled at 0.1 s, a step at 0.05 s is first seen at the hit t = 0.1.
  auto log = Simulate(R"(
file_format: 1
t_end: 0.3
log_dt: 0.01
blocks:
  ref: {type: step, time: 0.05, initial: 0, final: 1, sample_time: 0.1}
log: [ref.y]
)");
  const std::vector<double> y = Column(*log, "ref.y[0]");
  for (size_t k = 0; k < y.size(); ++k) {
    const double t = log->times()[k];
    EXPECT_EQ(y[k], t < 0.1 - 1e-9 ? 0.0 : 1.0) << "t = " << t;
  }
}

}  // namespace
}  // namespace blockflow
