#include "blockflow/blocks/nonlinear/backlash.h"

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

TEST(BacklashTest, HoldsInsideHalfTheDeadbandAndFollowsAtThatDistanceOutside) {
  // deadband 0.4 around y[k-1] = 1: u in [0.8, 1.2] leaves y at 1.
  BlockHarness h(std::make_unique<Backlash>("b", V{0.4}, V{0.0}, 4, SampleTime::Discrete(0.1)));
  h.SetDiscreteState({1.0, 1.0, 1.0, 1.0});
  h.SetInput("u", {1.15, 0.85, 1.5, 0.3});
  const V y = h.Output("y");
  EXPECT_EQ(y[0], 1.0);            // disengaged
  EXPECT_EQ(y[1], 1.0);            // disengaged
  EXPECT_DOUBLE_EQ(y[2], 1.3);     // engaged, driving up: u - 0.2
  EXPECT_DOUBLE_EQ(y[3], 0.5);     // engaged, driving down: u + 0.2
  EXPECT_EQ(h.DiscreteUpdate(), y);
}

// The output for the triangle u = t up to 1, 2 - t down to -0.5 at t = 2.5,
// then t - 3 up again, with deadband 0.4 and y(0) = 0, by hand: held at 0
// until u = 0.2, then u - 0.2 up to 0.8 at t = 1; held at 0.8 until u falls
// to 0.6 (t = 1.4), then u + 0.2 down to -0.3 at t = 2.5; held until u
// rises to -0.1 (t = 2.9), then u - 0.2.
double TriangleBacklash(double t) {
  if (t <= 0.2) return 0.0;
  if (t <= 1.0) return t - 0.2;
  if (t <= 1.4) return 0.8;
  if (t <= 2.5) return 2.2 - t;
  if (t <= 2.9) return -0.3;
  return t - 3.2;
}

TEST(BacklashTest, ATriangleInputGivesTheHandComputedOutput) {
  auto log = Simulate(R"(
file_format: 1
t_end: 3.5
blocks:
  up:    {type: ramp, slope: 1}
  down:  {type: ramp, slope: -2, start_time: 1}
  again: {type: ramp, slope: 2, start_time: 2.5}
  u:     {type: sum, signs: "+++"}
  b:     {type: backlash, deadband: 0.4, sample_time: 0.1}
connections:
  - up.y -> u.u0
  - down.y -> u.u1
  - again.y -> u.u2
  - u.y -> b.u
log: [u.y, b.y]
)");
  const V u = Column(*log, "u.y[0]");
  const V y = Column(*log, "b.y[0]");
  ASSERT_EQ(y.size(), 36u);
  for (size_t k = 0; k < y.size(); ++k) {
    const double t = log->times()[k];
    const double triangle = t <= 1.0 ? t : t <= 2.5 ? 2.0 - t : t - 3.0;
    ASSERT_NEAR(u[k], triangle, 1e-12) << "t = " << t;
    EXPECT_NEAR(y[k], TriangleBacklash(t), 1e-12) << "t = " << t;
  }
}

TEST(BacklashTest, StartsFromItsInitialOutput) {
  // initial 1, deadband 1: u = 0.7 is within 0.5 of it (y = 1), u = 0 is
  // not (y = 0.5).
  auto log = Simulate(R"(
file_format: 1
t_end: 0.1
blocks:
  a: {type: constant, value: [0.7, 0]}
  b: {type: backlash, initial: 1, sample_time: 0.1}
connections:
  - a.y -> b.u
log: [b.y]
)");
  EXPECT_EQ(Column(*log, "b.y[0]")[0], 1.0);
  EXPECT_EQ(Column(*log, "b.y[1]")[0], 0.5);
}

TEST(BacklashTest, RefusesANegativeDeadbandAndAContinuousSampleTime) {
  EXPECT_THROW(Backlash("b", V{-1.0}, V{0.0}, 1, SampleTime::Discrete(0.1)), std::invalid_argument);
  EXPECT_THROW(Backlash("b", V{1.0}, V{0.0}, 1, SampleTime::Continuous()), std::invalid_argument);
  InputError e = LoadError(R"(
file_format: 1
blocks:
  a: {type: constant, value: 1}
  b: {type: backlash, deadband: -0.2, sample_time: 0.1}
connections:
  - a.y -> b.u
)");
  FindDiagnostic(e, ErrorKind::kOutOfRange);
}

}  // namespace
}  // namespace blockflow
