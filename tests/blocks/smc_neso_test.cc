#include "blockflow/blocks/quadrotor/smc_neso.h"

#include <gtest/gtest.h>

#include <cmath>

#include "attitude_law_test_util.h"
#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::Simulate;

// docs/paper_blocks.md#smc_neso, written out independently of the block.
double SlidingVariable(double c, const double* z, double r, double rdot) {
  return c * (z[0] - r) + (z[1] - rdot);
}
double SmcNesoLaw(double c, double kk, double b, const double* z, double r, double rdot,
                  double rddot) {
  const double theta = z[0] - r, theta_dot = z[1] - rdot;
  return (1.0 / b) * (-kk * (c * theta + theta_dot) - c * theta_dot + rddot - z[2]);
}

const std::vector<double> kC = {3.0, 2.0, 5.0};
const std::vector<double> kKk = {4.0, 1.5, 0.5};
const std::vector<double> kB = {1.0 / 0.094, 12.0, -4.0};
const std::vector<double> kZ = {0.4, -0.2, 1.5, /**/ 1.5, -0.5, -3.0, /**/ 0.1, 2.0, 0.5};
const std::vector<double> kR = {1.0, 1.0, -0.1};
const std::vector<double> kRdot = {0.3, 0.5, 1.0};
const std::vector<double> kRddot = {-2.0, 0.25, 0.5};

BlockHarness MakeHarness() {
  BlockHarness h(std::make_unique<SmcNeso>("ctrl", 3, kC, kKk, kB));
  h.SetInput("z", kZ);
  h.SetInput("r", kR);
  h.SetInput("rdot", kRdot);
  h.SetInput("rddot", kRddot);
  return h;
}

TEST(SmcNesoTest, SmcNesoOutputEqualsTheLaw) {
  BlockHarness h = MakeHarness();
  const std::vector<double> u = h.Output("u");
  const std::vector<double> s = h.Output("s");
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s[i], SlidingVariable(kC[i], &kZ[3 * i], kR[i], kRdot[i]), 1e-14);
    EXPECT_NEAR(u[i], SmcNesoLaw(kC[i], kKk[i], kB[i], &kZ[3 * i], kR[i], kRdot[i], kRddot[i]),
                1e-12)
        << "channel " << i;
  }
  // By hand: s = -2.3, 0, 2; u = 0.094 (9.2 + 1.5 - 2 - 1.5),
  // (1/12)(0 + 2 + 0.25 + 3), (-1/4)(-1 - 5 + 0.5 - 0.5).
  EXPECT_NEAR(s[0], -2.3, 1e-14);
  EXPECT_EQ(s[1], 0.0);
  EXPECT_NEAR(u[0], 0.6768, 1e-12);
  EXPECT_NEAR(u[1], 0.4375, 1e-12);
  EXPECT_NEAR(u[2], 1.5, 1e-12);
}

TEST(SmcNesoTest, SmcNesoReadsItsGainsFromTheContext) {
  BlockHarness h = MakeHarness();
  const int block = h.context().diagram().FindBlock("ctrl");
  const std::vector<double> c = {1.0, 6.0, 2.0}, kk = {9.0, 2.0, 3.0}, b = {-3.0};
  h.context().SetParameter(block, h.block().FindParameter("c"), c);
  h.context().SetParameter(block, h.block().FindParameter("kk"), kk);
  h.context().SetParameter(block, h.block().FindParameter("b"), b);
  const std::vector<double> u = h.Output("u"), s = h.Output("s");
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s[i], SlidingVariable(c[i], &kZ[3 * i], kR[i], kRdot[i]), 1e-14);
    EXPECT_NEAR(u[i], SmcNesoLaw(c[i], kk[i], -3.0, &kZ[3 * i], kR[i], kRdot[i], kRddot[i]),
                1e-12);
  }
}

TEST(SmcNesoTest, SmcNesoUFeedsThroughFromEveryInputAndSFromAllButRddot) {
  SmcNeso law("ctrl", 2, {3.0}, {3.0}, {10.0});
  ASSERT_EQ(law.num_inputs(), 4);
  EXPECT_EQ(law.output(law.FindOutput("u")).feedthrough, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(law.output(law.FindOutput("s")).feedthrough, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(law.sample_time(), SampleTime::Discrete(0.02));
  BlockHarness h = MakeHarness();
  const std::vector<double> u0 = h.Output("u"), s0 = h.Output("s");
  h.SetInput("rddot", {1.0, 1.0, 1.0});
  EXPECT_EQ(h.Output("s"), s0);
  for (int i = 0; i < 3; ++i) EXPECT_NE(h.Output("u")[i], u0[i]);
  h.SetInput("rdot", {0.0, 0.0, 0.0});
  for (int i = 0; i < 3; ++i) EXPECT_NE(h.Output("s")[i], s0[i]);
}

TEST(SmcNesoTest, SmcNesoUnconnectedRdotAndRddotReadZeroInALoadedDiagram) {
  auto log = Simulate(R"(
file_format: 1
t_end: 0.04
blocks:
  z:    {type: constant, value: [0.4, -0.2, 1.5, 1.5, -0.5, -3.0]}
  r:    {type: constant, value: [1.0, 1.0]}
  ctrl: {type: smc_neso, width: 2, c: [3, 2], kk: [4, 1.5], b: [10, 12]}
connections:
  - z.y -> ctrl.z
  - r.y -> ctrl.r
log: [ctrl.u, ctrl.s]
)");
  ASSERT_EQ(log->num_rows(), 3u);
  const double c[2] = {3, 2}, kk[2] = {4, 1.5}, b[2] = {10, 12};
  for (int i = 0; i < 2; ++i) {
    const std::vector<double> u = Column(*log, "ctrl.u[" + std::to_string(i) + "]");
    const std::vector<double> s = Column(*log, "ctrl.s[" + std::to_string(i) + "]");
    for (size_t row = 0; row < u.size(); ++row) {
      EXPECT_NEAR(u[row], SmcNesoLaw(c[i], kk[i], b[i], &kZ[3 * i], kR[i], 0.0, 0.0), 1e-12);
      EXPECT_NEAR(s[row], SlidingVariable(c[i], &kZ[3 * i], kR[i], 0.0), 1e-14);
    }
  }
}

// With a perfect observer z = [x, x', f] on x'' = b u + f, the law gives
// Theta'' = -kk s - c Theta' for Theta = x - r, so s = c Theta + Theta'
// obeys s' = -kk s: s(t) = s(0) exp(-kk t), and then
// Theta(t) = Theta(0) exp(-c t) + s(0) (exp(-kk t) - exp(-c t)) / (c - kk).
// A sine reference makes rdot and rddot matter. The law holds u over
// Ts = 1 ms: both curves hold within 1% of |s(0)| and |Theta(0)|.
TEST(SmcNesoTest, SmcNesoSlidingVariableDecaysExponentiallyAndThetaConverges) {
  const std::vector<double> c = {3.0, 2.0}, kk = {5.0, 4.0};
  const std::vector<double> b = {1.0 / 0.094, 1.0 / 0.086};
  testing::PerfectObserverLoop loop;
  loop.law = "{type: smc_neso, width: 2, sample_time: 0.001, c: [3, 2], kk: [5, 4], b: " +
             testing::List(b) + "}";
  loop.reference = "{type: sine, amplitude: [0.3, 0.2], frequency: [0.2, 0.1], bias: [0.1, 0]}";
  loop.disturbance = "{type: sine, amplitude: [2, 1], frequency: [0.5, 0.3], phase: [1, 0]}";
  loop.b = b;
  loop.x0 = {1.0, -0.5};
  loop.v0 = {0.0, 0.5};
  loop.t_end = 5.0;
  loop.log_dt = 0.005;
  auto log = Simulate(testing::Yaml(loop));
  const std::vector<double>& t = log->times();
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("channel " + std::to_string(i));
    const std::string ch = "[" + std::to_string(i) + "]";
    const std::vector<double> x = Column(*log, "x.y" + ch), v = Column(*log, "v.y" + ch);
    const std::vector<double> r = Column(*log, "ref.y" + ch), rdot = Column(*log, "ref.ydot" + ch);
    const double theta0 = x[0] - r[0];
    const double s0 = c[i] * theta0 + (v[0] - rdot[0]);
    ASSERT_GT(std::fabs(s0), 0.5);
    double worst_s = 0.0, worst_theta = 0.0;
    for (size_t j = 0; j < t.size(); ++j) {
      const double theta = x[j] - r[j];
      const double s = c[i] * theta + (v[j] - rdot[j]);
      const double ec = std::exp(-c[i] * t[j]), ek = std::exp(-kk[i] * t[j]);
      worst_s = std::max(worst_s, std::fabs(s - s0 * ek));
      worst_theta =
          std::max(worst_theta, std::fabs(theta - (theta0 * ec + s0 * (ek - ec) / (c[i] - kk[i]))));
    }
    EXPECT_LE(worst_s, 0.01 * std::fabs(s0));
    EXPECT_LE(worst_theta, 0.01 * std::fabs(theta0));
    EXPECT_LT(std::fabs(x.back() - r.back()), 1e-3);  // converged
  }
}

}  // namespace
}  // namespace blockflow
