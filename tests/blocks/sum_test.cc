#include "blockflow/blocks/math/sum.h"

#include <gtest/gtest.h>

#include <cmath>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;

TEST(SumTest, SumAddsAndSubtractsBySign) {
  BlockHarness h(std::make_unique<Sum>("s", "+-+", 2));
  ASSERT_EQ(h.block().num_inputs(), 3);
  h.SetInput("u0", {1.0, 10.0});
  h.SetInput("u1", {4.0, -2.0});
  h.SetInput("u2", {0.5, 3.0});
  EXPECT_EQ(h.Output("y"), (std::vector<double>{1.0 - 4.0 + 0.5, 10.0 + 2.0 + 3.0}));
}

TEST(SumTest, SumIgnoresBarsAndSpacesInSigns) {
  Sum s("s", "|+ -", 1);
  EXPECT_EQ(s.num_inputs(), 2);
  BlockHarness h(std::make_unique<Sum>("s", "|+-", 1));
  h.SetInput("u0", {5.0});
  h.SetInput("u1", {3.0});
  EXPECT_EQ(h.Output("y")[0], 2.0);
}

TEST(SumTest, SumFeedsThroughFromEveryInput) {
  Sum s("s", "++-", 1);
  EXPECT_EQ(s.output(0).feedthrough, (std::vector<int>{0, 1, 2}));
}

TEST(SumTest, SumRejectsSignsOtherThanPlusAndMinus) {
  EXPECT_THROW(Sum("s", "+*", 1), std::invalid_argument);
  EXPECT_THROW(Sum("s", "|", 1), std::invalid_argument);
  InputError e = LoadError(R"(
file_format: 1
blocks:
  a: {type: constant, value: 1}
  s: {type: sum, signs: "+x"}
connections:
  - a.y -> s.u0
)");
  FindDiagnostic(e, ErrorKind::kBadValue);
}

TEST(SumTest, SumClosesAUnityFeedbackLoopAroundAnIntegrator) {
  // y' = r - y with r = 1: y = 1 - exp(-t). Logged every 50 ms, so that the
  // solver is not restarted every millisecond (see block_test_util.h).
  auto log = Simulate(R"(
file_format: 1
t_end: 3
log_dt: 0.05
solver: {type: cvode, rtol: 1e-9, atol: 1e-12}
blocks:
  r:   {type: constant, value: 1}
  e:   {type: sum, signs: "+-"}
  int: {type: integrator}
connections:
  - r.y -> e.u0
  - int.y -> e.u1
  - e.y -> int.u
log: [int.y, e.y]
)");
  const std::vector<double> y = Column(*log, "int.y[0]");
  const std::vector<double> e = Column(*log, "e.y[0]");
  for (size_t k = 0; k < y.size(); ++k) {
    const double t = log->times()[k];
    EXPECT_NEAR(y[k], 1.0 - std::exp(-t), 1e-7) << t;
    EXPECT_NEAR(e[k], std::exp(-t), 1e-7) << t;
  }
}

}  // namespace
}  // namespace blockflow
