#include "blockflow/blocks/math/compare_to_constant.h"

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

TEST(CompareToConstantTest, EachOperatorAgainstOneConstantPerChannel) {
  // Channel constants 2, 2, 2 against u = 1, 2, 3; then one constant each.
  const std::pair<Relation, V> table[] = {
      {Relation::kEq, {0, 1, 0}}, {Relation::kNe, {1, 0, 1}}, {Relation::kLt, {1, 0, 0}},
      {Relation::kLe, {1, 1, 0}}, {Relation::kGt, {0, 0, 1}}, {Relation::kGe, {0, 1, 1}},
  };
  for (const auto& [relation, expected] : table) {
    BlockHarness h(std::make_unique<CompareToConstant>("c", relation, V{2.0}, 3));
    h.SetInput("u", {1.0, 2.0, 3.0});
    EXPECT_EQ(h.Output("y"), expected) << static_cast<int>(relation);
  }
  BlockHarness h(std::make_unique<CompareToConstant>("c", Relation::kGt, V{0.0, 5.0, -1.0}, 3));
  h.SetInput("u", {1.0, 2.0, 3.0});
  EXPECT_EQ(h.Output("y"), (V{1.0, 0.0, 1.0}));
  EXPECT_EQ(h.ZeroCrossings(), (V{1.0, -3.0, 4.0}));  // u - constant
}

TEST(CompareToConstantTest, ResultHeldUntilTheCrossing) {
  BlockHarness h(std::make_unique<CompareToConstant>("c", Relation::kGe, V{1.0}, 1));
  h.SetInput("u", {0.5});
  EXPECT_EQ(h.Output("y"), (V{0.0}));
  h.FreezeModes();
  h.SetInput("u", {1.5});
  EXPECT_EQ(h.Output("y"), (V{0.0}));
  h.Cross({1});
  EXPECT_EQ(h.Output("y"), (V{1.0}));
  h.Cross({-1});
  EXPECT_EQ(h.Output("y"), (V{0.0}));
}

TEST(CompareToConstantTest, RefusesAConstantOfTheWrongCount) {
  EXPECT_THROW(CompareToConstant("c", Relation::kGe, V{1.0, 2.0}, 3), std::invalid_argument);
}

// t >= 0.3 from t = 0.3: the crossing is there, and the integral of y over
// [0, 1] is 0.7; with `zero_crossing: false` the switch waits for the
// major step at 0.5 (log_dt 0.25) and the integral is 0.5.
TEST(CompareToConstantTest, CrossingOfARampLocatedAtTheAnalyticTime) {
  for (auto [located, at, integral] :
       {std::tuple{"true", 0.3, 0.7}, std::tuple{"false", 0.5, 0.5}}) {
    SCOPED_TRACE(located);
    testing::EventRun run = SimulateWithEvents(std::string(R"(
file_format: 1
t_end: 1
log_dt: 0.25
solver: {type: ode45, rtol: 1e-10, atol: 1e-12}
blocks:
  t:   {type: ramp, slope: 1}
  c:   {type: compare_to_constant, operator: ">=", constant: 0.3, zero_crossing: )") +
                                               located + R"(}
  acc: {type: integrator}
connections:
  - t.y -> c.u
  - c.y -> acc.u
log: [acc.y]
)");
    const std::vector<double> times = run.events.TimesOf("c");
    ASSERT_EQ(times.size(), 1u);
    EXPECT_NEAR(times[0], at, 1e-8);
    EXPECT_NEAR(Column(*run.log, "acc.y[0]").back(), integral, 1e-8);
  }
}

}  // namespace
}  // namespace blockflow
