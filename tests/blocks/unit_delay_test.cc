#include "blockflow/blocks/discrete/unit_delay.h"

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

TEST(UnitDelayTest, UnitDelayOutputsItsStateAndStoresItsInput) {
  BlockHarness h(std::make_unique<UnitDelay>("z", std::vector<double>{5.0, -1.0}, 2,
                                             SampleTime::Discrete(0.1)));
  EXPECT_EQ(h.DiscreteState(), (std::vector<double>{5.0, -1.0}));
  h.SetInput("u", {7.0, 8.0});
  EXPECT_EQ(h.Output("y"), (std::vector<double>{5.0, -1.0}));  // not the input
  EXPECT_EQ(h.DiscreteUpdate(/* apply = */ true), (std::vector<double>{7.0, 8.0}));
  EXPECT_EQ(h.Output("y"), (std::vector<double>{7.0, 8.0}));
}

TEST(UnitDelayTest, UnitDelayHasNoDirectFeedthrough) {
  UnitDelay z("z", {0.0}, 3, SampleTime::Discrete(0.02));
  EXPECT_TRUE(z.output(0).feedthrough.empty());
  EXPECT_EQ(z.num_discrete_states(), 3);
}

TEST(UnitDelayTest, UnitDelayOutputsTheInputOfThePreviousHit) {
  // A ramp y = t sampled every 0.1 s: at hit k the delay shows (k-1) * 0.1,
  // and its initial value at k = 0.
  auto log = Simulate(R"(
file_format: 1
t_end: 1
blocks:
  ramp: {type: ramp}
  z:    {type: unit_delay, sample_time: 0.1, initial: 5}
connections:
  - ramp.y -> z.u
log: [z.y]
)");
  const std::vector<double> y = Column(*log, "z.y[0]");
  ASSERT_EQ(y.size(), 11u);
  EXPECT_EQ(y[0], 5.0);
  for (size_t k = 1; k < y.size(); ++k) EXPECT_NEAR(y[k], (k - 1) * 0.1, 1e-12) << k;
}

TEST(UnitDelayTest, InheritedUnitDelayRunsAtTheRateOfItsDriver) {
  auto log = Simulate(R"(
file_format: 1
t_end: 1
log_dt: 0.05
blocks:
  ramp: {type: ramp}
  hold: {type: zoh, sample_time: 0.2}
  z:    {type: unit_delay, sample_time: inherited}
connections:
  - ramp.y -> hold.u
  - hold.y -> z.u
log: [z.y]
)");
  const std::vector<double> y = Column(*log, "z.y[0]");
  for (size_t k = 0; k < y.size(); ++k) {
    const double t = log->times()[k];
    const long hit = static_cast<long>(std::floor(t / 0.2 + 1e-9));
    EXPECT_NEAR(y[k], hit == 0 ? 0.0 : (hit - 1) * 0.2, 1e-12) << "t = " << t;
  }
}

TEST(UnitDelayTest, InheritedUnitDelayWithoutADiscreteDriverIsRejected) {
  InputError e = LoadError(R"(
file_format: 1
blocks:
  ramp: {type: ramp}
  z:    {type: unit_delay, sample_time: inherited}
connections:
  - ramp.y -> z.u
)");
  FindDiagnostic(e, ErrorKind::kSampleTime);
}

TEST(UnitDelayTest, UnitDelayNeedsADiscreteOrInheritedSampleTime) {
  const char* kDiagram = R"(
file_format: 1
blocks:
  a: {type: constant, value: 1}
  z: {type: unit_delay%s}
connections:
  - a.y -> z.u
)";
  char text[256];
  std::snprintf(text, sizeof text, kDiagram, "");
  FindDiagnostic(LoadError(text), ErrorKind::kMissingParameter);
  std::snprintf(text, sizeof text, kDiagram, ", sample_time: continuous");
  FindDiagnostic(LoadError(text), ErrorKind::kSampleTime);
  EXPECT_THROW(UnitDelay("z", {0.0}, 1, SampleTime::Continuous()), std::invalid_argument);
}

TEST(UnitDelayTest, UnitDelayBreaksAnAlgebraicLoopIntoAnAccumulator) {
  // x[k+1] = x[k] + 1 with x[0] = 0: the delay shows k at hit k.
  auto log = Simulate(R"(
file_format: 1
t_end: 0.5
blocks:
  one: {type: constant, value: 1}
  acc: {type: sum, signs: "++"}
  z:   {type: unit_delay, sample_time: 0.1}
connections:
  - one.y -> acc.u0
  - z.y -> acc.u1
  - acc.y -> z.u
log: [z.y, acc.y]
)");
  const std::vector<double> z = Column(*log, "z.y[0]");
  const std::vector<double> acc = Column(*log, "acc.y[0]");
  ASSERT_EQ(z.size(), 6u);
  for (size_t k = 0; k < z.size(); ++k) {
    EXPECT_EQ(z[k], static_cast<double>(k));
    EXPECT_EQ(acc[k], static_cast<double>(k + 1));
  }
}

}  // namespace
}  // namespace blockflow
