#include "blockflow/blocks/nonlinear/multiport_switch.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "block_test_util.h"
#include "event_list_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::EventRun;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::SimulateWithEvents;
using V = std::vector<double>;
using Indexing = MultiportSwitch::Indexing;
using OutOfRange = MultiportSwitch::OutOfRange;

// Three data inputs of width 2: u0 = [10, 11], u1 = [20, 21], u2 = [30, 31].
BlockHarness Switch3(Indexing indexing, OutOfRange out_of_range) {
  BlockHarness h(std::make_unique<MultiportSwitch>("s", 3, indexing, out_of_range, 2));
  h.SetInput("u0", {10.0, 11.0});
  h.SetInput("u1", {20.0, 21.0});
  h.SetInput("u2", {30.0, 31.0});
  return h;
}

TEST(MultiportSwitchTest, OneBasedControlSelectsTheKthInputTruncatingTowardZero) {
  BlockHarness h = Switch3(Indexing::kOneBased, OutOfRange::kError);
  const std::vector<std::pair<double, V>> cases = {
      {1.0, {10.0, 11.0}}, {2.0, {20.0, 21.0}}, {3.0, {30.0, 31.0}}, {2.99, {20.0, 21.0}},
      {1.5, {10.0, 11.0}}};
  for (const auto& [control, y] : cases) {
    h.SetInput("control", {control});
    EXPECT_EQ(h.Output("y"), y) << control;
  }
}

TEST(MultiportSwitchTest, ZeroBasedControlZeroSelectsTheFirstInput) {
  BlockHarness h = Switch3(Indexing::kZeroBased, OutOfRange::kError);
  h.SetInput("control", {0.0});
  EXPECT_EQ(h.Output("y"), (V{10.0, 11.0}));
  h.SetInput("control", {-0.7});  // truncated toward zero: 0
  EXPECT_EQ(h.Output("y"), (V{10.0, 11.0}));
  h.SetInput("control", {2.0});
  EXPECT_EQ(h.Output("y"), (V{30.0, 31.0}));
}

TEST(MultiportSwitchTest, AnOutOfRangeControlIsAnErrorOrClipsToTheNearestEnd) {
  BlockHarness error = Switch3(Indexing::kOneBased, OutOfRange::kError);
  for (double control : {0.0, 0.99, 4.0, -1.0}) {
    error.SetInput("control", {control});
    EXPECT_THROW(error.Output("y"), std::out_of_range) << control;
  }
  BlockHarness clip = Switch3(Indexing::kOneBased, OutOfRange::kClip);
  clip.SetInput("control", {0.0});
  EXPECT_EQ(clip.Output("y"), (V{10.0, 11.0}));
  clip.SetInput("control", {7.0});
  EXPECT_EQ(clip.Output("y"), (V{30.0, 31.0}));
}

TEST(MultiportSwitchTest, TheSelectionChangesWhereTheTruncatedControlChanges) {
  // Level 2 (one_based): the next changes at control 3 (rising) and 2
  // (falling); for the truncation toward zero level 0 spans (-1, 1).
  BlockHarness h = Switch3(Indexing::kOneBased, OutOfRange::kClip);
  // (Output sets the modes from the signals, as at t = 0.)
  h.SetInput("control", {2.5});
  h.Output("y");
  EXPECT_EQ(h.ZeroCrossings(), (V{2.5 - 3.0, 2.5 - 2.0}));
  h.SetInput("control", {0.5});
  h.Output("y");
  EXPECT_EQ(h.ZeroCrossings(), (V{0.5 - 1.0, 0.5 + 1.0}));
  h.SetInput("control", {-1.5});
  h.Output("y");
  EXPECT_EQ(h.ZeroCrossings(), (V{-1.5 + 1.0, -1.5 + 2.0}));
  // Frozen: a control past the edge selects the old input until the crossing.
  h.SetInput("control", {1.5});
  EXPECT_EQ(h.Output("y"), (V{10.0, 11.0}));
  h.FreezeModes();
  h.SetInput("control", {2.1});
  EXPECT_EQ(h.Output("y"), (V{10.0, 11.0}));
  h.Cross({1, 0});
  EXPECT_EQ(h.Output("y"), (V{20.0, 21.0}));
}

TEST(MultiportSwitchTest, ARampingControlSwitchesAtTheLocatedIntegerTimes) {
  // control = 1 + t / 0.4 (one_based): u0 until t = 0.4, u1 until 0.8,
  // u2 after; x integrates y = 1, 2, 3 on those intervals.
  EventRun run;
  SimulateWithEvents(R"(
file_format: 1
t_end: 1
log_dt: 0.25
solver: {rtol: 1e-10, atol: 1e-12}
blocks:
  c:   {type: ramp, slope: 2.5, initial_output: 1}
  one: {type: constant, value: 1}
  two: {type: constant, value: 2}
  three: {type: constant, value: 3}
  s:   {type: multiport_switch, inputs: 3, width: 1}
  x:   {type: integrator}
connections:
  - c.y -> s.control
  - one.y -> s.u0
  - two.y -> s.u1
  - three.y -> s.u2
  - s.y -> x.u
log: [x.y]
)",
                     run);
  ASSERT_EQ(run.events.events.size(), 2u);
  EXPECT_NEAR(run.events.events[0].t, 0.4, 1e-9);
  EXPECT_NEAR(run.events.events[1].t, 0.8, 1e-9);
  const V x = Column(*run.log, "x.y[0]");
  for (size_t k = 0; k < x.size(); ++k) {
    const double t = run.log->times()[k];
    const double expected = t <= 0.4 ? t : t <= 0.8 ? 0.4 + 2.0 * (t - 0.4) : 1.2 + 3.0 * (t - 0.8);
    EXPECT_NEAR(x[k], expected, 1e-8) << "t = " << t;
  }
}

TEST(MultiportSwitchTest, AnOutOfRangeControlStopsTheRun) {
  // control = 1 + t / 0.4 reaches 3, selecting no input of two, at t = 0.8.
  EventRun run;
  try {
    SimulateWithEvents(R"(
file_format: 1
t_end: 2
blocks:
  c:   {type: ramp, slope: 2.5, initial_output: 1}
  one: {type: constant, value: 1}
  two: {type: constant, value: 2}
  s:   {type: multiport_switch, inputs: 2, width: 1}
  x:   {type: integrator}
connections:
  - c.y -> s.control
  - one.y -> s.u0
  - two.y -> s.u1
  - s.y -> x.u
log: [x.y]
)",
                       run);
    ADD_FAILURE() << "the run did not stop";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("selects no data input"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t = 0.8"), std::string::npos) << e.what();
  }
}

TEST(MultiportSwitchTest, RefusesZeroInputs) {
  EXPECT_THROW(MultiportSwitch("s", 0, Indexing::kOneBased, OutOfRange::kError, 1), std::invalid_argument);
  InputError e = LoadError(R"(
file_format: 1
blocks:
  c: {type: constant, value: 1}
  s: {type: multiport_switch, inputs: 0}
connections:
  - c.y -> s.control
)");
  FindDiagnostic(e, ErrorKind::kOutOfRange);
}

}  // namespace
}  // namespace blockflow
