#include "blockflow/blocks/math/relational_operator.h"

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

TEST(RelationalOperatorTest, EachOperatorOnLessEqualAndGreaterPairs) {
  // Channels: u1 < u2, u1 == u2, u1 > u2.
  const V u1{1.0, 2.0, 3.0}, u2{2.0, 2.0, 2.0};
  const std::pair<const char*, V> table[] = {
      {"==", {0, 1, 0}}, {"~=", {1, 0, 1}}, {"!=", {1, 0, 1}}, {"<", {1, 0, 0}},
      {"<=", {1, 1, 0}}, {">", {0, 0, 1}},  {">=", {0, 1, 1}},
  };
  for (const auto& [op, expected] : table) {
    BlockHarness h(std::make_unique<RelationalOperator>("r", RelationNamed(op), 3));
    h.SetInput("u1", u1);
    h.SetInput("u2", u2);
    EXPECT_EQ(h.Output("y"), expected) << op;
  }
  EXPECT_THROW(RelationNamed("=<"), std::invalid_argument);
}

TEST(RelationalOperatorTest, OrderingsHoldTheirResultUntilTheDifferenceCrosses) {
  BlockHarness h(std::make_unique<RelationalOperator>("r", Relation::kLt, 2));
  h.SetInput("u1", {1.0, 5.0});
  h.SetInput("u2", {2.0, 4.0});
  EXPECT_EQ(h.Output("y"), (V{1.0, 0.0}));
  EXPECT_EQ(h.ZeroCrossings(), (V{-1.0, 1.0}));  // u1 - u2
  h.FreezeModes();
  h.SetInput("u1", {3.0, 3.0});  // both crossed, not yet located
  EXPECT_EQ(h.Output("y"), (V{1.0, 0.0}));
  h.Cross({1, -1});
  EXPECT_EQ(h.Output("y"), (V{0.0, 1.0}));
}

TEST(RelationalOperatorTest, EqualityHasNoZeroCrossings) {
  EXPECT_EQ(RelationalOperator("r", Relation::kEq, 2).num_zero_crossings(), 0);
  EXPECT_EQ(RelationalOperator("r", Relation::kNe, 2).num_modes(), 0);
  EXPECT_EQ(RelationalOperator("r", Relation::kGe, 2).num_zero_crossings(), 2);
}

// sin(pi t) > 0.5 holds on (1/6, 5/6): the crossings are located there, and
// the integral of y over [0, 1] is 2/3.
TEST(RelationalOperatorTest, CrossingsOfASineLocatedAtTheAnalyticTimes) {
  testing::EventRun run = SimulateWithEvents(R"(
file_format: 1
t_end: 1
log_dt: 0.25
solver: {type: ode45, rtol: 1e-10, atol: 1e-12}
blocks:
  s:    {type: sine, amplitude: 1, frequency: 0.5}
  half: {type: constant, value: 0.5}
  r:    {type: relational_operator, operator: ">"}
  acc:  {type: integrator}
connections:
  - s.y -> r.u1
  - half.y -> r.u2
  - r.y -> acc.u
log: [acc.y, r.y]
)");
  const std::vector<double> times = run.events.TimesOf("r");
  ASSERT_EQ(times.size(), 2u);
  EXPECT_NEAR(times[0], 1.0 / 6.0, 1e-8);
  EXPECT_NEAR(times[1], 5.0 / 6.0, 1e-8);
  EXPECT_EQ(run.events.events[0].direction, 1);
  EXPECT_EQ(run.events.events[1].direction, -1);
  EXPECT_NEAR(Column(*run.log, "acc.y[0]").back(), 2.0 / 3.0, 1e-8);
  EXPECT_EQ(Column(*run.log, "r.y[0]"), (V{0.0, 1.0, 1.0, 1.0, 0.0}));  // t = 0, 0.25, ..., 1
}

}  // namespace
}  // namespace blockflow
