#include "blockflow/blocks/math/dot_product.h"

#include <gtest/gtest.h>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using V = std::vector<double>;

double Dot(const V& a, const V& b) {
  BlockHarness h(std::make_unique<DotProduct>("d", static_cast<int>(a.size())));
  h.SetInput("u1", a);
  h.SetInput("u2", b);
  const V y = h.Output("y");
  EXPECT_EQ(y.size(), 1u);
  return y[0];
}

TEST(DotProductTest, SumOfTheElementwiseProducts) {
  EXPECT_EQ(Dot({1.0, 2.0, 3.0}, {4.0, -5.0, 6.0}), 12.0);  // 4 - 10 + 18
  EXPECT_EQ(Dot({2.5}, {-4.0}), -10.0);
  EXPECT_EQ(Dot({1.0, 1.0, 0.0}, {1.0, -1.0, 7.0}), 0.0);  // orthogonal
  EXPECT_EQ(Dot({3.0, 4.0}, {3.0, 4.0}), 25.0);           // |u|^2
}

TEST(DotProductTest, TakesItsWidthFromTheInputAndGivesOneValue) {
  LoadedDiagram d = testing::Load(R"(
file_format: 1
blocks:
  a: {type: constant, value: [1, 2, 3, 4]}
  b: {type: constant, value: [1, 0, 1, 0]}
  d: {type: dot_product}
connections:
  - a.y -> d.u1
  - b.y -> d.u2
log: [d.y]
)");
  const Block& b = d.diagram->block(d.diagram->FindBlock("d"));
  EXPECT_EQ(b.input(0).width, 4);
  EXPECT_EQ(b.input(1).width, 4);
  EXPECT_EQ(b.output(0).width, 1);
  EXPECT_EQ(b.output(0).feedthrough, (std::vector<int>{0, 1}));
  const V y = testing::Column(*testing::Simulate(R"(
file_format: 1
t_end: 0.1
blocks:
  a: {type: constant, value: [1, 2, 3, 4]}
  b: {type: constant, value: [1, 0, 1, 0]}
  d: {type: dot_product}
connections:
  - a.y -> d.u1
  - b.y -> d.u2
log: [d.y]
)"), "d.y[0]");
  ASSERT_FALSE(y.empty());
  for (double v : y) EXPECT_EQ(v, 4.0);  // 1 + 3
}

}  // namespace
}  // namespace blockflow
