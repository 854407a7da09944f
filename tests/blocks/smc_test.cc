#include "blockflow/blocks/quadrotor/smc.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "attitude_law_test_util.h"
#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;

// docs/paper_blocks.md#smc, written out independently of the block.
double Sign(double s) { return s > 0 ? 1.0 : (s < 0 ? -1.0 : 0.0); }
double SlidingVariable(double k, double z1, double z2, double r, double rdot) {
  return k * (z1 - r) + (z2 - rdot);
}
// `phi` <= 0 means the sign switching of the paper.
double SmcLaw(double k, double eta, double b, double phi, const double* z, double r, double rdot,
              double rddot) {
  const double edot = z[1] - rdot;
  const double s = SlidingVariable(k, z[0], z[1], r, rdot);
  const double sw = phi > 0 ? std::clamp(s / phi, -1.0, 1.0) : Sign(s);
  return -(1.0 / b) * (k * edot - rddot + z[2]) - eta * sw;
}

// Three channels with different numbers: s < 0, s = 0 exactly, s > 0 (and
// a negative b).
const std::vector<double> kK = {3.0, 2.0, 5.0};
const std::vector<double> kEta = {0.5, 0.8, 0.2};
const std::vector<double> kB = {1.0 / 0.094, 12.0, -4.0};
const std::vector<double> kZ = {0.4, -0.2, 1.5, /**/ 1.5, -0.5, -3.0, /**/ 0.1, 2.0, 0.5};
const std::vector<double> kR = {1.0, 1.0, -0.1};
const std::vector<double> kRdot = {0.3, 0.5, 1.0};
const std::vector<double> kRddot = {-2.0, 0.25, 0.5};

BlockHarness MakeHarness(Smc::Switching switching, std::vector<double> phi) {
  BlockHarness h(std::make_unique<Smc>("ctrl", 3, kK, kEta, kB, switching, std::move(phi)));
  h.SetInput("z", kZ);
  h.SetInput("r", kR);
  h.SetInput("rdot", kRdot);
  h.SetInput("rddot", kRddot);
  return h;
}

TEST(SmcTest, SmcOutputEqualsTheLawWithSignSwitching) {
  BlockHarness h = MakeHarness(Smc::Switching::kSign, {0.1});
  const std::vector<double> u = h.Output("u");
  const std::vector<double> s = h.Output("s");
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s[i], SlidingVariable(kK[i], kZ[3 * i], kZ[3 * i + 1], kR[i], kRdot[i]), 1e-14);
    EXPECT_NEAR(u[i], SmcLaw(kK[i], kEta[i], kB[i], 0.0, &kZ[3 * i], kR[i], kRdot[i], kRddot[i]),
                1e-12)
        << "channel " << i;
  }
  // By hand: s = -2.3, 0, 2; u = -0.094 (-1.5 + 2 + 1.5) + 0.5,
  // -(1/12)(-2 - 0.25 - 3) - 0, (1/4)(5 - 0.5 + 0.5) - 0.2.
  EXPECT_NEAR(s[0], -2.3, 1e-14);
  EXPECT_EQ(s[1], 0.0);
  EXPECT_NEAR(s[2], 2.0, 1e-14);
  EXPECT_NEAR(u[0], 0.312, 1e-12);
  EXPECT_NEAR(u[1], 0.4375, 1e-12);  // sign(0) = 0: no switching term
  EXPECT_NEAR(u[2], 1.05, 1e-12);
}

TEST(SmcTest, SmcSatIsLinearInsideTheBoundaryLayerAndSaturatesOutside) {
  // Channel 0 has s = -2.3, channel 2 s = 2: inside the layer with phi = 4,
  // outside with phi = 1. Channel 1 has s = 0.
  BlockHarness h = MakeHarness(Smc::Switching::kSat, {4.0, 0.3, 1.0});
  std::vector<double> u = h.Output("u");
  const double ideal[3] = {0.312 - 0.5, 0.4375, 1.05 + 0.2};  // u without the switching term
  EXPECT_NEAR(u[0], ideal[0] - 0.5 * (-2.3 / 4.0), 1e-12);
  EXPECT_NEAR(u[1], ideal[1], 1e-12);
  EXPECT_NEAR(u[2], ideal[2] - 0.2 * 1.0, 1e-12);
  // The boundary layer is a parameter of the context: swap inside/outside.
  const int block = h.context().diagram().FindBlock("ctrl");
  const std::vector<double> phi = {1.0, 0.3, 4.0};
  h.context().SetParameter(block, h.block().FindParameter("phi"), phi);
  u = h.Output("u");
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(u[i], SmcLaw(kK[i], kEta[i], kB[i], phi[i], &kZ[3 * i], kR[i], kRdot[i], kRddot[i]),
                1e-12);
  EXPECT_NEAR(u[0], ideal[0] + 0.5, 1e-12);
  EXPECT_NEAR(u[2], ideal[2] - 0.2 * 0.5, 1e-12);
}

TEST(SmcTest, SmcReadsItsGainsFromTheContext) {
  BlockHarness h = MakeHarness(Smc::Switching::kSign, {0.1});
  const int block = h.context().diagram().FindBlock("ctrl");
  const std::vector<double> k = {1.5, 4.0, 0.5}, eta = {2.0}, b = {8.0, -9.0, 3.0};
  h.context().SetParameter(block, h.block().FindParameter("k"), k);
  h.context().SetParameter(block, h.block().FindParameter("eta"), eta);
  h.context().SetParameter(block, h.block().FindParameter("b"), b);
  const std::vector<double> u = h.Output("u");
  const std::vector<double> s = h.Output("s");
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s[i], SlidingVariable(k[i], kZ[3 * i], kZ[3 * i + 1], kR[i], kRdot[i]), 1e-14);
    EXPECT_NEAR(u[i], SmcLaw(k[i], 2.0, b[i], 0.0, &kZ[3 * i], kR[i], kRdot[i], kRddot[i]), 1e-12);
  }
}

TEST(SmcTest, SmcUFeedsThroughFromEveryInputAndSFromAllButRddot) {
  Smc smc("ctrl", 2, {3.0}, {0.5}, {10.0});
  ASSERT_EQ(smc.num_inputs(), 4);
  EXPECT_EQ(smc.output(smc.FindOutput("u")).feedthrough, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(smc.output(smc.FindOutput("s")).feedthrough, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(smc.sample_time(), SampleTime::Discrete(0.02));
  // Behaviourally: rddot moves u and not s; rdot moves both.
  BlockHarness h = MakeHarness(Smc::Switching::kSign, {0.1});
  const std::vector<double> u0 = h.Output("u"), s0 = h.Output("s");
  h.SetInput("rddot", {1.0, 1.0, 1.0});
  EXPECT_EQ(h.Output("s"), s0);
  for (int i = 0; i < 3; ++i) EXPECT_NE(h.Output("u")[i], u0[i]);
  h.SetInput("rdot", {0.0, 0.0, 0.0});
  for (int i = 0; i < 3; ++i) EXPECT_NE(h.Output("s")[i], s0[i]);
}

TEST(SmcTest, SmcUnconnectedRdotAndRddotReadZeroInALoadedDiagram) {
  auto log = Simulate(R"(
file_format: 1
t_end: 0.04
blocks:
  z:    {type: constant, value: [0.4, -0.2, 1.5, 1.5, -0.5, -3.0]}
  r:    {type: constant, value: [1.0, 1.0]}
  ctrl: {type: smc, width: 2, k: [3, 2], eta: [0.5, 0.8], b: [10, 12]}
connections:
  - z.y -> ctrl.z
  - r.y -> ctrl.r
log: [ctrl.u, ctrl.s]
)");
  ASSERT_EQ(log->num_rows(), 3u);  // hits at 0, 0.02, 0.04
  const double k[2] = {3, 2}, eta[2] = {0.5, 0.8}, b[2] = {10, 12};
  for (int i = 0; i < 2; ++i) {
    const std::vector<double> u = Column(*log, "ctrl.u[" + std::to_string(i) + "]");
    const std::vector<double> s = Column(*log, "ctrl.s[" + std::to_string(i) + "]");
    for (size_t row = 0; row < u.size(); ++row) {
      EXPECT_NEAR(u[row], SmcLaw(k[i], eta[i], b[i], 0.0, &kZ[3 * i], kR[i], 0.0, 0.0), 1e-12);
      EXPECT_NEAR(s[row], SlidingVariable(k[i], kZ[3 * i], kZ[3 * i + 1], kR[i], 0.0), 1e-14);
    }
  }
}

TEST(SmcTest, SmcRefusesBadGainsAndSwitching) {
  const std::string head =
      "file_format: 1\nblocks:\n  z: {type: constant, value: [0, 0, 0]}\n"
      "  r: {type: constant, value: 0}\n  ctrl: {type: smc, b: 10, ";
  const std::string tail = "}\nconnections:\n  - z.y -> ctrl.z\n  - r.y -> ctrl.r\n";
  FindDiagnostic(LoadError(head + "k: 0" + tail), ErrorKind::kOutOfRange);
  FindDiagnostic(LoadError(head + "eta: -0.1" + tail), ErrorKind::kOutOfRange);
  FindDiagnostic(LoadError(head + "switching: sat, phi: 0" + tail), ErrorKind::kOutOfRange);
  FindDiagnostic(LoadError(head + "switching: tanh" + tail), ErrorKind::kBadValue);
  EXPECT_THROW(Smc("c", 2, {0.0}, {0.5}, {10.0}), std::invalid_argument);
  EXPECT_THROW(Smc("c", 2, {3.0}, {-1.0}, {10.0}), std::invalid_argument);
  EXPECT_THROW(Smc("c", 2, {3.0, 1.0, 2.0}, {0.5}, {10.0}), std::invalid_argument);
  EXPECT_THROW(Smc("c", 2, {3.0}, {0.5}, {10.0}, Smc::Switching::kSat, {0.0}),
               std::invalid_argument);
}

// The paper's reaching argument, on x'' = b u + f with |f| <= F and a
// perfect observer z = [x, x', f]: in continuous time
//   s' = k edot + b u + f - rddot = -b eta sign(s) + (f - z3) = -b eta sign(s),
// so |s| reaches 0 no later than |s(0)| / (b eta). The law is sampled at Ts
// and held, so s only reaches a band of width O(b eta Ts): one hold moves s
// by b eta Ts (1 + k Ts / 2) plus terms of order Ts^2 (from the variation
// of f, rddot and edot over the hold), so once s has crossed zero |s| stays
// near b eta Ts. We take the band |s| <= 1.5 b eta Ts, and check that s(t)
// (from the plant's states, between the hits too) enters it no later than
// |s(0)| / (b eta) + Ts and never leaves it, and that it does not get there
// faster than a rate of 1.1 b eta allows (twice the eta would fail both).
TEST(SmcTest, SmcReachesTheSlidingBandInFiniteTimeOnADoubleIntegrator) {
  const double ts = 0.02;
  const std::vector<double> k = {3.0, 2.0}, eta = {0.5, 0.3}, b = {1.0 / 0.094, 1.0 / 0.086};
  testing::PerfectObserverLoop loop;
  loop.law = "{type: smc, width: 2, sample_time: 0.02, k: [3, 2], eta: [0.5, 0.3], b: " +
             testing::List(b) + "}";
  // A moving reference, so that rdot and rddot matter.
  loop.reference = "{type: sine, amplitude: [0.3, 0.2], frequency: [0.2, 0.1]}";
  loop.disturbance = "{type: sine, amplitude: [2, 1], frequency: [0.5, 0.3], phase: [1, 0]}";
  loop.b = b;
  loop.x0 = {1.0, -1.5};
  loop.v0 = {0.0, 0.5};
  loop.log_s = true;
  loop.t_end = 3.0;
  auto log = Simulate(testing::Yaml(loop));
  const std::vector<double>& t = log->times();
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("channel " + std::to_string(i));
    const std::string ch = "[" + std::to_string(i) + "]";
    const std::vector<double> x = Column(*log, "x.y" + ch), v = Column(*log, "v.y" + ch);
    const std::vector<double> r = Column(*log, "ref.y" + ch), rdot = Column(*log, "ref.ydot" + ch);
    const std::vector<double> logged_s = Column(*log, "ctrl.s" + ch);
    std::vector<double> s(t.size());
    for (size_t j = 0; j < t.size(); ++j) s[j] = k[i] * (x[j] - r[j]) + (v[j] - rdot[j]);
    const double b_eta = b[i] * eta[i];
    const double band = 1.5 * b_eta * ts;
    const double reach_bound = std::fabs(s[0]) / b_eta;
    ASSERT_GT(std::fabs(s[0]), 10 * band);  // a real reaching phase
    size_t enter = t.size();
    for (size_t j = 0; j < t.size(); ++j)
      if (std::fabs(s[j]) <= band) { enter = j; break; }
    ASSERT_LT(enter, t.size()) << "s never reached the band";
    EXPECT_LE(t[enter], reach_bound + ts);
    EXPECT_GE(t[enter], (std::fabs(s[0]) - band) / (1.1 * b_eta));
    double worst = 0.0;
    for (size_t j = enter; j < t.size(); ++j) worst = std::max(worst, std::fabs(s[j]));
    EXPECT_LE(worst, band) << "s left the band after t = " << t[enter];
    // The block's s output is the same sliding variable, sampled at its hits.
    int hits = 0;
    for (size_t j = 0; j < t.size(); ++j) {
      const double kth = t[j] / ts;
      if (std::fabs(kth - std::round(kth)) > 1e-9) continue;
      EXPECT_NEAR(logged_s[j], s[j], 1e-9) << "t = " << t[j];
      ++hits;
    }
    EXPECT_EQ(hits, 151);
  }
}

}  // namespace
}  // namespace blockflow
