#include "blockflow/blocks/quadrotor/ladrc.h"

#include <gtest/gtest.h>

#include <cmath>

#include "attitude_law_test_util.h"
#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::Simulate;

// docs/paper_blocks.md#ladrc, written out independently of the block.
double LadrcLaw(double omega_c, double b, const double* z, double r) {
  const double u0 = omega_c * omega_c * (r - z[0]) - 2.0 * omega_c * z[1];
  return (u0 - z[2]) / b;
}

const std::vector<double> kOmegaC = {6.0, 10.0, 2.5};
const std::vector<double> kB = {1.0 / 0.094, 12.0, -4.0};
const std::vector<double> kZ = {0.4, -0.2, 1.5, /**/ 1.5, -0.5, -3.0, /**/ 0.1, 2.0, 0.5};
const std::vector<double> kR = {1.0, 1.0, -0.1};

BlockHarness MakeHarness() {
  BlockHarness h(std::make_unique<Ladrc>("ctrl", 3, kOmegaC, kB));
  h.SetInput("z", kZ);
  h.SetInput("r", kR);
  h.SetInput("rdot", {0.3, 0.5, 1.0});
  h.SetInput("rddot", {-2.0, 0.25, 0.5});
  return h;
}

TEST(LadrcTest, LadrcOutputEqualsThePdLawWithDisturbanceRejection) {
  BlockHarness h = MakeHarness();
  const std::vector<double> u = h.Output("u");
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(u[i], LadrcLaw(kOmegaC[i], kB[i], &kZ[3 * i], kR[i]), 1e-12) << "channel " << i;
  // By hand: u0 = 36 * 0.6 + 12 * 0.2 = 24, -50 + 10 = -40, -1.25 - 10 = -11.25.
  EXPECT_NEAR(u[0], (24.0 - 1.5) * 0.094, 1e-12);
  EXPECT_NEAR(u[1], -37.0 / 12.0, 1e-12);
  EXPECT_NEAR(u[2], 2.9375, 1e-12);
}

TEST(LadrcTest, LadrcReadsItsGainsFromTheContext) {
  BlockHarness h = MakeHarness();
  const int block = h.context().diagram().FindBlock("ctrl");
  const std::vector<double> omega_c = {3.0, 1.0, 7.0}, b = {5.0};
  h.context().SetParameter(block, h.block().FindParameter("omega_c"), omega_c);
  h.context().SetParameter(block, h.block().FindParameter("b"), b);
  const std::vector<double> u = h.Output("u");
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(u[i], LadrcLaw(omega_c[i], 5.0, &kZ[3 * i], kR[i]), 1e-12);
}

TEST(LadrcTest, LadrcUFeedsThroughFromZAndROnly) {
  Ladrc law("ctrl", 2, {6.0}, {10.0});
  ASSERT_EQ(law.num_inputs(), 4);  // rdot and rddot are declared all the same
  EXPECT_TRUE(law.input(law.FindInput("rdot")).optional);
  EXPECT_TRUE(law.input(law.FindInput("rddot")).optional);
  EXPECT_EQ(law.output(law.FindOutput("u")).feedthrough, (std::vector<int>{0, 1}));
  EXPECT_EQ(law.sample_time(), SampleTime::Discrete(0.02));
  BlockHarness h = MakeHarness();
  const std::vector<double> u = h.Output("u");
  h.SetInput("rdot", {7.0, 8.0, 9.0});
  h.SetInput("rddot", {-7.0, -8.0, -9.0});
  EXPECT_EQ(h.Output("u"), u);
}

TEST(LadrcTest, LadrcWithoutRdotAndRddotLoadsAndComputesTheLaw) {
  auto log = Simulate(R"(
file_format: 1
t_end: 0.02
blocks:
  z:    {type: constant, value: [0.4, -0.2, 1.5, 1.5, -0.5, -3.0]}
  r:    {type: constant, value: [1.0, 1.0]}
  ctrl: {type: ladrc, width: 2, omega_c: [6, 10], b: [10, 12]}
connections:
  - z.y -> ctrl.z
  - r.y -> ctrl.r
log: [ctrl.u]
)");
  const double omega_c[2] = {6, 10}, b[2] = {10, 12};
  for (int i = 0; i < 2; ++i)
    for (double u : Column(*log, "ctrl.u[" + std::to_string(i) + "]"))
      EXPECT_NEAR(u, LadrcLaw(omega_c[i], b[i], &kZ[3 * i], kR[i]), 1e-12);
}

// With a perfect observer z = [x, x', f], x'' = b u + f becomes
// e'' + 2 omega_c e' + omega_c^2 e = 0 for the error e = x - r of a step r:
// from e(0) = -R, e'(0) = 0, e(t) = -R (1 + omega_c t) exp(-omega_c t). The
// law holds u over Ts = 1 ms; the error stays within 1% of R of that curve
// (a disturbance of amplitude 2 that the law did not cancel would move it
// by up to 2 / omega_c^2 = 5.6% of R in channel 0).
TEST(LadrcTest, LadrcStepErrorIsTheCriticallyDampedResponse) {
  const std::vector<double> omega_c = {6.0, 10.0}, step = {1.0, -0.5};
  const std::vector<double> b = {1.0 / 0.094, 1.0 / 0.086};
  testing::PerfectObserverLoop loop;
  loop.law = "{type: ladrc, width: 2, sample_time: 0.001, omega_c: [6, 10], b: " +
             testing::List(b) + "}";
  loop.reference = "{type: step, time: 0, final: [1.0, -0.5]}";
  loop.disturbance = "{type: sine, amplitude: [2, 1], frequency: [0.5, 0.3], phase: [1, 0]}";
  loop.b = b;
  loop.x0 = {0.0, 0.0};
  loop.v0 = {0.0, 0.0};
  loop.t_end = 2.0;
  loop.log_dt = 0.005;
  auto log = Simulate(testing::Yaml(loop));
  const std::vector<double>& t = log->times();
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("channel " + std::to_string(i));
    const std::string ch = "[" + std::to_string(i) + "]";
    const std::vector<double> x = Column(*log, "x.y" + ch), r = Column(*log, "ref.y" + ch);
    double worst = 0.0;
    for (size_t j = 0; j < t.size(); ++j) {
      const double w = omega_c[i];
      const double expected = -step[i] * (1.0 + w * t[j]) * std::exp(-w * t[j]);
      worst = std::max(worst, std::fabs((x[j] - r[j]) - expected));
    }
    EXPECT_LE(worst, 0.01 * std::fabs(step[i]));
    EXPECT_NEAR(x.back(), step[i], 0.01 * std::fabs(step[i]));
  }
}

// feedforward: reference adds 2 omega_c rdot + rddot to u0 (docs/paper_blocks.md#ladrc),
// so that u now feeds through from all four inputs.
TEST(LadrcTest, LadrcReferenceFeedforwardAddsTheReferenceRateAndAcceleration) {
  BlockHarness h(std::make_unique<Ladrc>("ctrl", 3, kOmegaC, kB, SampleTime::Discrete(0.02),
                                         Ladrc::Feedforward::kReference));
  h.SetInput("z", kZ);
  h.SetInput("r", kR);
  const std::vector<double> rdot = {0.3, 0.5, 1.0}, rddot = {-2.0, 0.25, 0.5};
  h.SetInput("rdot", rdot);
  h.SetInput("rddot", rddot);
  const std::vector<double> u = h.Output("u");
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(u[i], LadrcLaw(kOmegaC[i], kB[i], &kZ[3 * i], kR[i]) + (2.0 * kOmegaC[i] * rdot[i] + rddot[i]) / kB[i],
                1e-12)
        << "channel " << i;
  EXPECT_EQ(h.block().output(h.block().FindOutput("u")).feedthrough, (std::vector<int>{0, 1, 2, 3}));
}

// A sine reference under a perfect observer, from rest at r(0) = 0: with
// the feedforward the error obeys e'' + 2 omega_c e' + omega_c^2 e = 0 from
// e(0) = 0, e'(0) = -rdot(0) = -2 pi f A, so e(t) = -2 pi f A t exp(-omega_c t)
// up to the 1 ms hold; without it the error is the lag of the second-order
// filter omega_c^2 / (s + omega_c)^2, here |1 - H(j 2 pi f)| A = 0.73 A, so
// the same bound fails.
TEST(LadrcTest, LadrcReferenceFeedforwardTracksASineWithNoLag) {
  const double w = 6.0, amplitude = 0.5, f = 0.4;
  for (const std::string feedforward : {"reference", "none"}) {
    SCOPED_TRACE("feedforward: " + feedforward);
    testing::PerfectObserverLoop loop;
    loop.law = "{type: ladrc, sample_time: 0.001, omega_c: 6, b: 10, feedforward: " + feedforward + "}";
    loop.reference = "{type: sine, amplitude: 0.5, frequency: 0.4}";
    loop.disturbance = "{type: sine, amplitude: 2, frequency: 0.5, phase: 1}";
    loop.b = {10.0};
    loop.x0 = {0.0};
    loop.v0 = {0.0};
    loop.t_end = 5.0;
    loop.log_dt = 0.005;
    auto log = Simulate(testing::Yaml(loop));
    const std::vector<double>& t = log->times();
    const std::vector<double> x = Column(*log, "x.y[0]"), r = Column(*log, "ref.y[0]");
    double worst = 0.0, late = 0.0;
    for (size_t j = 0; j < t.size(); ++j) {
      const double expected = -2.0 * M_PI * f * amplitude * t[j] * std::exp(-w * t[j]);
      worst = std::max(worst, std::fabs((x[j] - r[j]) - expected));
      if (t[j] >= 2.0) late = std::max(late, std::fabs(x[j] - r[j]));
    }
    if (feedforward == "reference") {
      EXPECT_LE(worst, 0.01 * amplitude);
      EXPECT_LE(late, 0.01 * amplitude);
    } else {
      EXPECT_GT(late, 0.5 * amplitude);
    }
  }
}

}  // namespace
}  // namespace blockflow
