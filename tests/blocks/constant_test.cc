#include "blockflow/blocks/sources/constant.h"

#include <gtest/gtest.h>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"
#include "blockflow/engine/context.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::Simulate;

TEST(ConstantTest, ConstantOutputsItsValueWithTheValuesWidth) {
  BlockHarness h(std::make_unique<Constant>("c", std::vector<double>{1.5, -2.0, 3.0}));
  EXPECT_EQ(h.block().num_inputs(), 0);
  EXPECT_EQ(h.block().output(0).width, 3);
  EXPECT_EQ(h.Output("y"), (std::vector<double>{1.5, -2.0, 3.0}));
}

TEST(ConstantTest, ConstantHasAConstantSampleTimeAndNoState) {
  Constant c("c", {1.0});
  EXPECT_TRUE(c.sample_time().is_constant());
  EXPECT_EQ(c.num_continuous_states(), 0);
  EXPECT_EQ(c.num_discrete_states(), 0);
}

TEST(ConstantTest, ConstantValueCanBeOverriddenFromTheContext) {
  BlockHarness h(std::make_unique<Constant>("c", std::vector<double>{1.0, 2.0}));
  const int b = h.context().diagram().FindBlock("c");
  const int p = h.block().FindParameter("value");
  ASSERT_GE(p, 0);
  const std::vector<double> v{-4.0, 7.5};
  h.context().SetParameter(b, p, v);
  EXPECT_EQ(h.Output("y"), v);
}

TEST(ConstantTest, ConstantHoldsItsValueForTheWholeRun) {
  // Integrating the constant gives value * t at every logged time.
  auto log = Simulate(R"(
file_format: 1
t_end: 2
blocks:
  c:   {type: constant, value: [2, -0.5]}
  int: {type: integrator, width: 2}
connections:
  - c.y -> int.u
log: [c.y, int.y]
)");
  const std::vector<double> t = log->times();
  const std::vector<double> c0 = Column(*log, "c.y[0]");
  const std::vector<double> i0 = Column(*log, "int.y[0]");
  const std::vector<double> i1 = Column(*log, "int.y[1]");
  ASSERT_GT(t.size(), 100u);
  EXPECT_DOUBLE_EQ(t.back(), 2.0);
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(c0[k], 2.0);
    EXPECT_NEAR(i0[k], 2.0 * t[k], 1e-6);
    EXPECT_NEAR(i1[k], -0.5 * t[k], 1e-6);
  }
}

}  // namespace
}  // namespace blockflow
