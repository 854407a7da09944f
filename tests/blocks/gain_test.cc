#include "blockflow/blocks/math/gain.h"

#include <gtest/gtest.h>

#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

TEST(GainTest, ScalarGainMultipliesEveryChannel) {
  BlockHarness h(std::make_unique<Gain>("k", std::vector<double>{2.5}, 3));
  h.SetInput("u", {1.0, -2.0, 4.0});
  EXPECT_EQ(h.Output("y"), (std::vector<double>{2.5, -5.0, 10.0}));
}

TEST(GainTest, MatrixGainIsTheMatrixProduct) {
  Eigen::MatrixXd k(2, 3);
  k << 1, 2, 3, 4, 5, 6;
  BlockHarness h(std::make_unique<Gain>("k", k));
  EXPECT_EQ(h.block().input(0).width, 3);
  EXPECT_EQ(h.block().output(0).width, 2);
  h.SetInput("u", {1.0, 0.5, -1.0});
  EXPECT_EQ(h.Output("y"), (std::vector<double>{1 + 1 - 3, 4 + 2.5 - 6}));
}

TEST(GainTest, OutputFeedsThroughFromInput) {
  Gain g("k", {1.0}, 1);
  EXPECT_EQ(g.output(0).feedthrough, std::vector<int>{0});
}

}  // namespace
}  // namespace blockflow
