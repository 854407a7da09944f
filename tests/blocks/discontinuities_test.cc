// The blocks with zero crossings, one at a time (BlockHarness): outputs
// from the signals as at t = 0, the functions they hand the solver, and
// what a crossing does to their modes and state (docs/semantics.md, "Zero
// crossings and modes"). Their crossings in runs are in
// tests/engine/zero_crossing_test.cc.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <vector>

#include "blockflow/blocks/continuous/integrator.h"
#include "blockflow/blocks/nonlinear/dead_zone.h"
#include "blockflow/blocks/nonlinear/hit_crossing.h"
#include "blockflow/blocks/nonlinear/relay.h"
#include "blockflow/blocks/nonlinear/saturation.h"
#include "blockflow/blocks/nonlinear/sign.h"
#include "blockflow/blocks/nonlinear/switch.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using V = std::vector<double>;

TEST(SignTest, SignAndItsHeldModeUntilACrossing) {
  BlockHarness h(std::make_unique<SignOrAbs>("s", SignOrAbs::Function::kSign, 3));
  h.SetInput("u", {-2.0, 0.0, 3.0});
  EXPECT_EQ(h.Output("y"), (V{-1.0, 0.0, 1.0}));
  EXPECT_EQ(h.ZeroCrossings(), (V{-2.0, 0.0, 3.0}));
  // Frozen modes: u past zero does not change y until the crossing.
  h.FreezeModes();
  h.SetInput("u", {1e-3, 0.0, 3.0});
  EXPECT_EQ(h.Output("y"), (V{-1.0, 0.0, 1.0}));
  h.Cross({1, 0, 0});
  EXPECT_EQ(h.Output("y"), (V{1.0, 0.0, 1.0}));
}

TEST(AbsTest, AbsIsModeTimesInputSoThatItIsSmoothBetweenCrossings) {
  BlockHarness h(std::make_unique<SignOrAbs>("a", SignOrAbs::Function::kAbs, 2));
  h.SetInput("u", {-2.0, 3.0});
  EXPECT_EQ(h.Output("y"), (V{2.0, 3.0}));
  h.FreezeModes();
  h.SetInput("u", {0.5, 3.0});  // crossed, not yet located: y = -u
  EXPECT_EQ(h.Output("y"), (V{-0.5, 3.0}));
  h.Cross({1, 0});
  EXPECT_EQ(h.Output("y"), (V{0.5, 3.0}));
}

TEST(DeadZoneTest, ZeroInsideTheExcessOutside) {
  BlockHarness h(std::make_unique<DeadZone>("d", V{-0.5}, V{0.5}, 3));
  h.SetInput("u", {-1.0, 0.2, 2.0});
  EXPECT_EQ(h.Output("y"), (V{-0.5, 0.0, 1.5}));
  EXPECT_EQ(h.ZeroCrossings(), (V{-0.5, -1.5, 0.7, -0.3, 2.5, 1.5}));
  EXPECT_THROW(DeadZone("d", V{1.0}, V{0.0}, 1), std::invalid_argument);
}

TEST(DeadZoneTest, AJumpAcrossTheZoneEndsBeyondIt) {
  BlockHarness h(std::make_unique<DeadZone>("d", V{-0.5}, V{0.5}, 1));
  h.SetInput("u", {-1.0});
  EXPECT_EQ(h.Output("y"), (V{-0.5}));
  h.FreezeModes();
  h.SetInput("u", {2.0});
  h.Cross({1, 1});  // both ends crossed rising at one major step
  EXPECT_EQ(h.Modes(), (V{1.0}));
  EXPECT_EQ(h.Output("y"), (V{1.5}));
  h.SetInput("u", {-2.0});
  h.Cross({-1, -1});
  EXPECT_EQ(h.Modes(), (V{-1.0}));
}

TEST(SaturationTest, SaturationKeepsItsBranchUntilTheCrossing) {
  BlockHarness h(std::make_unique<Saturation>("s", V{-1.0}, V{1.0}, 1));
  h.SetInput("u", {0.5});
  EXPECT_EQ(h.Output("y"), (V{0.5}));
  h.FreezeModes();
  h.SetInput("u", {1.2});  // past the limit, not yet located
  EXPECT_EQ(h.Output("y"), (V{1.2}));
  h.Cross({0, 1});
  EXPECT_EQ(h.Output("y"), (V{1.0}));
  h.SetInput("u", {0.9});
  h.Cross({0, -1});
  EXPECT_EQ(h.Output("y"), (V{0.9}));
}

TEST(RelayTest, OnAboveOnPointOffBelowOffPointUnchangedBetween) {
  Relay::Points p{{0.5}, {-0.5}, {10.0}, {-10.0}};
  BlockHarness h(std::make_unique<Relay>("r", p, 2));
  h.SetInput("u", {0.7, 0.0});
  EXPECT_EQ(h.Output("y"), (V{10.0, -10.0}));  // starts on only at u >= on_point
  EXPECT_EQ(h.ZeroCrossings(), (V{0.7 - 0.5, 0.7 + 0.5, -0.5, 0.5}));
  EXPECT_EQ(h.block().zero_crossing_directions(), (std::vector<int>{1, -1, 1, -1}));
  h.FreezeModes();
  h.SetInput("u", {0.0, 0.0});  // in the band: stays on
  EXPECT_EQ(h.Output("y"), (V{10.0, -10.0}));
  h.Cross({0, -1, 1, 0});  // channel 0 fell through off_point, 1 rose through on_point
  EXPECT_EQ(h.Output("y"), (V{-10.0, 10.0}));
  EXPECT_THROW(Relay("r", {{-1.0}, {1.0}, {1.0}, {0.0}}, 1), std::invalid_argument);
}

TEST(SwitchTest, CriteriaOnTheControlInput) {
  for (const auto& [criterion, at_threshold] :
       {std::pair{Switch::Criterion::kGe, 1.0}, std::pair{Switch::Criterion::kGt, 3.0}}) {
    BlockHarness h(std::make_unique<Switch>("s", criterion, V{0.5}, 1));
    h.SetInput("u1", {1.0});
    h.SetInput("u3", {3.0});
    h.SetInput("u2", {0.5});
    EXPECT_EQ(h.Output("y"), (V{at_threshold}));
    h.SetInput("u2", {0.6});
    EXPECT_EQ(h.Output("y"), (V{1.0}));
    h.SetInput("u2", {0.4});
    EXPECT_EQ(h.Output("y"), (V{3.0}));
  }
  BlockHarness ne(std::make_unique<Switch>("s", Switch::Criterion::kNe, V{0.0}, 1));
  ne.SetInput("u1", {1.0});
  ne.SetInput("u3", {3.0});
  ne.SetInput("u2", {0.0});
  EXPECT_EQ(ne.Output("y"), (V{3.0}));
  ne.SetInput("u2", {-2.0});
  EXPECT_EQ(ne.Output("y"), (V{1.0}));
  EXPECT_EQ(ne.ZeroCrossings(), (V{-2.0}));
}

TEST(HitCrossingTest, PulseAtTheCrossingInstantAndACount) {
  BlockHarness h(std::make_unique<HitCrossing>("h", V{1.0}, 0, 1));
  h.SetInput("u", {0.5});
  EXPECT_EQ(h.Output("count"), (V{0.0}));
  EXPECT_EQ(h.ZeroCrossings(), (V{-0.5}));
  h.Output("y");  // sets the modes from the signal, once
  h.SetTime(2.5);
  h.Cross({1});
  EXPECT_EQ(h.Output("y"), (V{1.0}));
  EXPECT_EQ(h.Output("count"), (V{1.0}));
  h.SetTime(2.6);
  EXPECT_EQ(h.Output("y"), (V{0.0}));
  h.Cross({-1});
  EXPECT_EQ(h.Output("count"), (V{2.0}));
}

TEST(IntegratorTest, ResetSetsTheStateToTheExternalInitialCondition) {
  Integrator::Options o;
  o.reset = Integrator::Reset::kFalling;
  o.external_initial = true;
  const double inf = std::numeric_limits<double>::infinity();
  BlockHarness h(std::make_unique<Integrator>("x", V{0.0, 0.0}, V{-inf}, V{inf}, o));
  EXPECT_EQ(h.block().zero_crossing_directions(), (std::vector<int>{-1}));
  h.SetInput("u", {1.0, 1.0});
  h.SetInput("reset", {0.25});
  h.SetInput("x0", {5.0, -6.0});
  EXPECT_EQ(h.ZeroCrossings(), (V{0.25}));
  h.SetContinuousState({3.0, 4.0});
  h.Cross({-1});
  EXPECT_EQ(h.ContinuousState(), (V{5.0, -6.0}));
  EXPECT_EQ(h.Output("y"), (V{5.0, -6.0}));
}

TEST(IntegratorTest, LimitHoldsTheStateUntilTheInputTurnsBack) {
  BlockHarness h(std::make_unique<Integrator>("x", V{0.0}, V{-1.0}, V{1.0}));
  h.SetInput("u", {2.0});
  h.SetContinuousState({0.5});
  EXPECT_EQ(h.ZeroCrossings(), (V{1.5, -0.5}));  // x - lower, x - upper
  EXPECT_EQ(h.Derivatives(), (V{2.0}));
  h.FreezeModes();
  h.SetContinuousState({1.0 + 1e-12});  // the solver went a hair past
  h.Cross({0, 1});
  EXPECT_EQ(h.ContinuousState(), (V{1.0}));  // put exactly on the limit
  EXPECT_EQ(h.Derivatives(), (V{0.0}));
  // Held: the upper function is u, which falls through 0 to free x.
  h.SetInput("u", {-0.5});
  EXPECT_EQ(h.ZeroCrossings()[1], -0.5);
  EXPECT_EQ(h.Derivatives(), (V{0.0}));
  h.Cross({0, -1});
  EXPECT_EQ(h.Derivatives(), (V{-0.5}));
}

TEST(IntegratorTest, WithoutLimitsOrResetItHasNoZeroCrossings) {
  const double inf = std::numeric_limits<double>::infinity();
  Integrator x("x", V{0.0}, V{-inf}, V{inf});
  EXPECT_EQ(x.num_zero_crossings(), 0);
  EXPECT_EQ(x.num_modes(), 0);
}

}  // namespace
}  // namespace blockflow
