#include "blockflow/blocks/math/logical_operator.h"

#include <gtest/gtest.h>

#include <string>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"
#include "event_list_util.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::SimulateWithEvents;
using Op = LogicalOperator::Operator;
using V = std::vector<double>;

// The four channels are the rows of a two-input truth table: (F, F), (F,
// T), (T, F), (T, T), with "true" written as values other than 1.
TEST(LogicalOperatorTest, TwoInputTruthTables) {
  const V a{0.0, 0.0, -0.5, 2.0}, b{0.0, 3.0, 0.0, -1e-9};
  const std::pair<Op, V> table[] = {
      {Op::kAnd, {0, 0, 0, 1}}, {Op::kOr, {0, 1, 1, 1}},  {Op::kNand, {1, 1, 1, 0}},
      {Op::kNor, {1, 0, 0, 0}}, {Op::kXor, {0, 1, 1, 0}},
  };
  for (const auto& [op, expected] : table) {
    BlockHarness h(std::make_unique<LogicalOperator>("l", op, 2, 4));
    h.SetInput("u0", a);
    h.SetInput("u1", b);
    EXPECT_EQ(h.Output("y"), expected) << static_cast<int>(op);
  }
}

TEST(LogicalOperatorTest, ThreeInputsXorIsOddParity) {
  // Channels: none, one, two, three inputs true.
  const V u0{0, 1, 1, 1}, u1{0, 0, 1, 1}, u2{0, 0, 0, 1};
  const std::pair<Op, V> table[] = {
      {Op::kAnd, {0, 0, 0, 1}}, {Op::kOr, {0, 1, 1, 1}}, {Op::kXor, {0, 1, 0, 1}},
      {Op::kNor, {1, 0, 0, 0}},
  };
  for (const auto& [op, expected] : table) {
    BlockHarness h(std::make_unique<LogicalOperator>("l", op, 3, 4));
    h.SetInput("u0", u0);
    h.SetInput("u1", u1);
    h.SetInput("u2", u2);
    EXPECT_EQ(h.Output("y"), expected) << static_cast<int>(op);
  }
}

TEST(LogicalOperatorTest, NotNegatesItsOneInput) {
  BlockHarness h(std::make_unique<LogicalOperator>("l", Op::kNot, 1, 3));
  h.SetInput("u0", {0.0, 1.0, -7.0});
  EXPECT_EQ(h.Output("y"), (V{1.0, 0.0, 0.0}));
  EXPECT_THROW(LogicalOperator("l", Op::kNot, 2, 1), std::invalid_argument);
  EXPECT_THROW(LogicalOperator("l", Op::kAnd, 0, 1), std::invalid_argument);
}

TEST(LogicalOperatorTest, NotHasOneInputByDefaultTheOthersTwo) {
  LoadedDiagram d = testing::Load(R"(
file_format: 1
blocks:
  a:   {type: constant, value: [0, 1]}
  not: {type: logical_operator, operator: NOT}
  and: {type: logical_operator}
connections:
  - a.y -> not.u0
  - a.y -> and.u0
  - a.y -> and.u1
)");
  EXPECT_EQ(d.diagram->block(d.diagram->FindBlock("not")).num_inputs(), 1);
  EXPECT_EQ(d.diagram->block(d.diagram->FindBlock("and")).num_inputs(), 2);
  EXPECT_EQ(d.diagram->block(d.diagram->FindBlock("and")).output(0).width, 2);
}

// (sin(pi t) > 0.5) AND (t < 0.5) holds on (1/6, 0.5): the output follows
// the located crossings of the comparisons, and its integral is 1/3.
TEST(LogicalOperatorTest, AndOfTwoComparisonsSwitchesAtTheirCrossings) {
  testing::EventRun run = SimulateWithEvents(R"(
file_format: 1
t_end: 1
log_dt: 0.25
solver: {type: ode45, rtol: 1e-10, atol: 1e-12}
blocks:
  s:     {type: sine, amplitude: 1, frequency: 0.5}
  t:     {type: ramp, slope: 1}
  above: {type: compare_to_constant, operator: ">", constant: 0.5}
  early: {type: compare_to_constant, operator: "<", constant: 0.5}
  both:  {type: logical_operator, operator: AND}
  acc:   {type: integrator}
connections:
  - s.y -> above.u
  - t.y -> early.u
  - above.y -> both.u0
  - early.y -> both.u1
  - both.y -> acc.u
log: [acc.y]
)");
  ASSERT_EQ(run.events.TimesOf("early").size(), 1u);
  EXPECT_NEAR(run.events.TimesOf("early")[0], 0.5, 1e-8);
  EXPECT_NEAR(Column(*run.log, "acc.y[0]").back(), 1.0 / 3.0, 1e-8);
}

}  // namespace
}  // namespace blockflow
