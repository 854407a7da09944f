#include "blockflow/blocks/math/min_max.h"

#include <gtest/gtest.h>

#include <string>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"
#include "event_list_util.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::SimulateWithEvents;
using V = std::vector<double>;

TEST(MinMaxTest, ElementwiseOverSeveralInputsTiesToTheFirst) {
  for (auto [f, expected, modes] : {std::tuple{MinMax::Function::kMax, V{3.0, 5.0}, V{1.0, 0.0}},
                                   std::tuple{MinMax::Function::kMin, V{-1.0, 2.0}, V{2.0, 1.0}}}) {
    BlockHarness h(std::make_unique<MinMax>("m", f, 3, 2));
    h.SetInput("u0", {1.0, 5.0});
    h.SetInput("u1", {3.0, 2.0});
    h.SetInput("u2", {-1.0, 5.0});
    EXPECT_EQ(h.Output("y"), expected);
    EXPECT_EQ(h.Modes(), modes);  // max's channel 1: u0 and u2 tie, u0 wins
  }
}

TEST(MinMaxTest, OneInputReducesOverItsElements) {
  BlockHarness max(std::make_unique<MinMax>("m", MinMax::Function::kMax, 1, 4));
  max.SetInput("u0", {4.0, -2.0, 7.0, 7.0});
  EXPECT_EQ(max.Output("y"), (V{7.0}));
  EXPECT_EQ(max.Modes(), (V{2.0}));
  BlockHarness min(std::make_unique<MinMax>("m", MinMax::Function::kMin, 1, 4));
  min.SetInput("u0", {4.0, -2.0, 7.0, -2.5});
  EXPECT_EQ(min.Output("y"), (V{-2.5}));
  EXPECT_EQ(min.block().output(0).width, 1);
}

TEST(MinMaxTest, SelectionHeldUntilTheCandidateThatOvertookItCrosses) {
  BlockHarness h(std::make_unique<MinMax>("m", MinMax::Function::kMax, 3, 1));
  h.SetInput("u0", {2.0});
  h.SetInput("u1", {1.0});
  h.SetInput("u2", {-4.0});
  EXPECT_EQ(h.Output("y"), (V{2.0}));
  // g_k = u_sel - u_k, falling only.
  EXPECT_EQ(h.ZeroCrossings(), (V{0.0, 1.0, 6.0}));
  EXPECT_EQ(h.block().zero_crossing_directions(), (std::vector<int>{-1, -1, -1}));
  h.FreezeModes();
  h.SetInput("u1", {2.5});  // overtook u0, not yet located: y is still u0
  EXPECT_EQ(h.Output("y"), (V{2.0}));
  EXPECT_EQ(h.ZeroCrossings(), (V{0.0, -0.5, 6.0}));
  h.Cross({0, -1, 0});
  EXPECT_EQ(h.Output("y"), (V{2.5}));
  EXPECT_EQ(h.ZeroCrossings(), (V{0.5, 0.0, 6.5}));
}

TEST(MinMaxTest, MinFunctionsArePositiveWhileTheSelectionHolds) {
  BlockHarness h(std::make_unique<MinMax>("m", MinMax::Function::kMin, 2, 1));
  h.SetInput("u0", {2.0});
  h.SetInput("u1", {5.0});
  EXPECT_EQ(h.Output("y"), (V{2.0}));
  EXPECT_EQ(h.ZeroCrossings(), (V{0.0, 3.0}));  // u_k - u_sel
}

TEST(MinMaxTest, RefusesNoInputs) {
  EXPECT_THROW(MinMax("m", MinMax::Function::kMin, 0, 1), std::invalid_argument);
}

// max(t, 0.5) switches from the constant to the ramp at t = 0.5, where the
// crossing is located; its integral over [0, 1] is 0.25 + 0.375 = 0.625.
// Unlocated, the switch waits for the major step at 0.6 (log_dt 0.3), and
// the integral is 0.3 + 0.32 = 0.62.
TEST(MinMaxTest, TheSwitchIsLocatedAtTheAnalyticTime) {
  for (auto [located, integral] : {std::pair{"true", 0.625}, std::pair{"false", 0.62}}) {
    SCOPED_TRACE(located);
    testing::EventRun run = SimulateWithEvents(std::string(R"(
file_format: 1
t_end: 1
log_dt: 0.3
solver: {type: ode45, rtol: 1e-10, atol: 1e-12}
blocks:
  t:    {type: ramp, slope: 1}
  half: {type: constant, value: 0.5}
  m:    {type: min_max, function: max, inputs: 2, zero_crossing: )") + located + R"(}
  acc:  {type: integrator}
connections:
  - t.y -> m.u0
  - half.y -> m.u1
  - m.y -> acc.u
log: [acc.y, m.y]
)");
    const std::vector<double> times = run.events.TimesOf("m");
    ASSERT_EQ(times.size(), 1u);
    EXPECT_NEAR(times[0], std::string(located) == "true" ? 0.5 : 0.6, 1e-8);
    EXPECT_EQ(run.events.events[0].function, 0);  // u0 overtook u1
    EXPECT_NEAR(Column(*run.log, "acc.y[0]").back(), integral, 1e-8);
  }
}

}  // namespace
}  // namespace blockflow
