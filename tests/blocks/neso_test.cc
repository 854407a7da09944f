#include "blockflow/blocks/quadrotor/neso.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "block_test_util.h"
#include "blockflow/blocks/quadrotor/leso.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;

constexpr double kB = 1.0 / 0.094;

// The paper's NESO (docs/paper_blocks.md#figure-3): beta = [120, 480, 2025], alpha1 = 0.5,
// alpha2 = 0.25, delta = 0.01, b0 = b.
NesoParameters PaperGains() {
  NesoParameters p;
  p.beta1 = {120.0};
  p.beta2 = {480.0};
  p.beta3 = {2025.0};
  p.b0 = {kB};
  return p;
}

TEST(NesoTest, FalIsContinuousAtDelta) {
  for (double delta : {0.01, 0.3, 2.0}) {
    for (double alpha : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      SCOPED_TRACE("delta " + std::to_string(delta) + ", alpha " + std::to_string(alpha));
      const double inside = Fal(delta, alpha, delta);  // the linear branch
      const double outside = Fal(std::nextafter(delta, 2 * delta), alpha, delta);
      EXPECT_NEAR(inside, std::pow(delta, alpha), 1e-15);
      EXPECT_NEAR(outside, inside, 1e-14);
      // Just inside, the linear branch is about to reach the same value.
      const double h = 1e-9 * delta;
      EXPECT_NEAR(Fal(delta - h, alpha, delta), inside, 2e-9 * std::max(1.0, inside));
      EXPECT_NEAR(Fal(delta + h, alpha, delta), inside, 2e-9 * std::max(1.0, inside));
    }
  }
}

TEST(NesoTest, FalIsOddWithSlopeDeltaToTheAlphaMinusOneInsideAndPowerOutside) {
  for (double alpha : {0.25, 0.5, 0.8}) {
    for (double e : {0.0, 1e-4, 0.004, 0.01, 0.02, 0.5, 3.0, 40.0})
      EXPECT_EQ(Fal(-e, alpha, 0.01), -Fal(e, alpha, 0.01)) << e;
  }
  EXPECT_DOUBLE_EQ(Fal(0.005, 0.5, 0.01), 0.005 * 10.0);  // 0.01^(0.5 - 1) = 10
  EXPECT_DOUBLE_EQ(Fal(-0.005, 0.25, 0.01), -0.005 * std::pow(0.01, -0.75));
  EXPECT_DOUBLE_EQ(Fal(4.0, 0.5, 0.01), 2.0);
  EXPECT_DOUBLE_EQ(Fal(-16.0, 0.25, 0.01), -2.0);
  EXPECT_EQ(Fal(0.0, 0.5, 0.01), 0.0);
}

TEST(NesoTest, NesoDerivativesAreTheObserverEquations) {
  NesoParameters p = PaperGains();
  BlockHarness h(std::make_unique<Neso>("obs", p, 1));
  h.SetContinuousState({0.5, -1.0, 3.0});
  h.SetInput("y", {0.2});
  h.SetInput("u", {0.7});
  const double e = 0.5 - 0.2;  // outside the linear zone
  const std::vector<double> zdot = h.Derivatives();
  EXPECT_NEAR(zdot[0], -1.0 - 120.0 * e, 1e-12);
  EXPECT_NEAR(zdot[1], 3.0 - 480.0 * std::pow(e, 0.5) + kB * 0.7, 1e-12);
  EXPECT_NEAR(zdot[2], -2025.0 * std::pow(e, 0.25), 1e-12);
  EXPECT_EQ(h.Output("z"), (std::vector<double>{0.5, -1.0, 3.0}));
}

TEST(NesoTest, NesoHasNoDirectFeedthroughAndChannelMajorState) {
  NesoParameters p = PaperGains();
  p.initial = {1, 2, 3, 4, 5, 6};
  BlockHarness h(std::make_unique<Neso>("obs", p, 2));
  EXPECT_TRUE(h.block().output(0).feedthrough.empty());
  EXPECT_TRUE(h.block().sample_time().is_continuous());
  EXPECT_EQ(h.block().output(0).width, 6);
  EXPECT_EQ(h.ContinuousState(), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  // Channel 1's error moves only channel 1's derivatives.
  h.SetInput("y", {1.0, 4.0 - 0.5});
  h.SetInput("u", {0.0, 0.0});
  const std::vector<double> zdot = h.Derivatives();
  EXPECT_EQ(zdot[0], 2.0);  // channel 0: e = 0, z1' = z2
  EXPECT_EQ(zdot[1], 3.0);
  EXPECT_EQ(zdot[2], 0.0);
  EXPECT_NEAR(zdot[3], 5.0 - 120.0 * 0.5, 1e-12);
}

TEST(NesoTest, NesoLinearZoneIsTheLesoAtOmega40) {
  // Inside |e| <= delta, fal(e, alpha, delta) = delta^(alpha - 1) e, so the
  // paper's betas give the gains [120, 480 * 10, 2025 * 31.62...], the LESO's
  // [3 w, 3 w^2, w^3] at w = 40 (the last to 0.06 %).
  BlockHarness neso(std::make_unique<Neso>("obs", PaperGains(), 1));
  BlockHarness leso(std::make_unique<Leso>("obs", std::vector<double>{40.0},
                                           std::vector<double>{kB}, std::vector<double>{0.0}, 1));
  const std::vector<double> z = {0.1 + 0.004, 2.0, -3.0};  // e = 0.004 < delta
  for (BlockHarness* h : {&neso, &leso}) {
    h->SetContinuousState(z);
    h->SetInput("y", {0.1});
    h->SetInput("u", {0.6});
  }
  const std::vector<double> n = neso.Derivatives(), l = leso.Derivatives();
  const double e = 0.004;
  EXPECT_NEAR(n[0], 2.0 - 120.0 * e, 1e-12);
  EXPECT_NEAR(n[1], -3.0 - 480.0 * 10.0 * e + kB * 0.6, 1e-12);
  EXPECT_NEAR(n[2], -2025.0 * std::pow(0.01, -0.75) * e, 1e-12);
  // The gains, from the block's derivatives: (derivative - its value at
  // e = 0) / -e.
  const double gain1 = (n[0] - 2.0) / -e, gain2 = (n[1] - (-3.0 + kB * 0.6)) / -e,
               gain3 = n[2] / -e;
  EXPECT_NEAR(gain1, 3 * 40.0, 1e-9);
  EXPECT_NEAR(gain2, 3 * 40.0 * 40.0, 1e-8);
  EXPECT_NEAR(gain3, 2025.0 * 31.6227766016838, 1e-6);
  EXPECT_NEAR(gain3, 40.0 * 40.0 * 40.0, 6e-4 * 64000.0);
  // And the LESO's derivatives agree to that accuracy.
  EXPECT_NEAR(n[0], l[0], 1e-12);
  EXPECT_NEAR(n[1], l[1], 1e-9);
  EXPECT_NEAR(n[2], l[2], 6e-4 * std::fabs(l[2]));
  EXPECT_GT(std::fabs(l[2]), 200.0);
}

TEST(NesoTest, NesoReadsItsGainsFromTheContext) {
  BlockHarness h(std::make_unique<Neso>("obs", PaperGains(), 1));
  h.SetContinuousState({0.5, 0.0, 0.0});
  h.SetInput("y", {0.0});
  h.SetInput("u", {0.0});
  const int block = h.context().diagram().FindBlock("obs");
  auto set = [&](const char* name, double v) {
    const std::vector<double> value = {v};
    h.context().SetParameter(block, h.block().FindParameter(name), value);
  };
  set("beta1", 7.0);
  EXPECT_NEAR(h.Derivatives()[0], -7.0 * 0.5, 1e-15);
  set("beta3", 16.0);
  set("alpha2", 0.5);
  EXPECT_NEAR(h.Derivatives()[2], -16.0 * std::sqrt(0.5), 1e-14);
  set("delta", 1.0);  // now e = 0.5 is in the linear zone: fal = e / 1^(1 - alpha)
  EXPECT_NEAR(h.Derivatives()[2], -16.0 * 0.5, 1e-14);
  set("b0", 2.0);
  h.SetInput("u", {3.0});
  set("beta2", 1.0);
  EXPECT_NEAR(h.Derivatives()[1], -0.5 + 6.0, 1e-14);
}

TEST(NesoTest, NesoConvergesToStateAndConstantDisturbance) {
  // The double integrator x'' = b u + f with f = 2.5, x(0) = 0.3, x'(0) =
  // -0.2, u = 0.5 sin(2 pi 1.3 t); the NESO starts at z = 0, far outside its
  // linear zone.
  auto log = Simulate(R"(
file_format: 1
t_end: 3
log_dt: 0.02
solver: {type: cvode, rtol: 1e-11, atol: 1e-13}
blocks:
  u:     {type: sine, amplitude: 0.5, frequency: 1.3}
  gain:  {type: gain, k: "= 1/0.094"}
  f:     {type: constant, value: 2.5}
  accel: {type: sum, signs: "++"}
  rate:  {type: integrator, initial: -0.2}
  angle: {type: integrator, initial: 0.3}
  obs:   {type: neso, beta1: 120, beta2: 480, beta3: 2025, b0: "= 1/0.094"}
connections:
  - u.y -> gain.u
  - gain.y -> accel.u0
  - f.y -> accel.u1
  - accel.y -> rate.u
  - rate.y -> angle.u
  - angle.y -> obs.y
  - u.y -> obs.u
log: [angle.y, rate.y, obs.z]
)");
  const std::vector<double> x = Column(*log, "angle.y[0]"), v = Column(*log, "rate.y[0]");
  const std::vector<double> z1 = Column(*log, "obs.z[0]"), z2 = Column(*log, "obs.z[1]"),
                            z3 = Column(*log, "obs.z[2]");
  double angle = 0, rate = 0, disturbance = 0, largest_error = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    largest_error = std::max(largest_error, std::fabs(z1[k] - x[k]));
    if (log->times()[k] < 2.0) continue;
    angle = std::max(angle, std::fabs(z1[k] - x[k]));
    rate = std::max(rate, std::fabs(z2[k] - v[k]));
    disturbance = std::max(disturbance, std::fabs(z3[k] - 2.5));
  }
  EXPECT_GT(largest_error, 0.1);  // it started outside the linear zone
  // Measured: about 1e-13, 3e-12 and 3e-11.
  EXPECT_LT(angle, 1e-10);
  EXPECT_LT(rate, 1e-9);
  EXPECT_LT(disturbance, 1e-8);
}

TEST(NesoTest, NesoRejectsBadParameters) {
  const char* kDiagram = R"(
file_format: 1
blocks:
  y:   {type: constant, value: 1}
  obs: {type: neso, %s}
connections:
  - y.y -> obs.y
  - y.y -> obs.u
)";
  auto error_of = [&](const char* params) {
    char text[512];
    std::snprintf(text, sizeof text, kDiagram, params);
    return LoadError(text);
  };
  FindDiagnostic(error_of("beta1: 120, beta2: 480, beta3: 2025"), ErrorKind::kMissingParameter);
  FindDiagnostic(error_of("beta1: 120, beta2: 480, b0: 10"), ErrorKind::kMissingParameter);
  FindDiagnostic(error_of("beta1: 0, beta2: 480, beta3: 2025, b0: 10"), ErrorKind::kOutOfRange);
  FindDiagnostic(error_of("beta1: 120, beta2: 480, beta3: 2025, b0: 10, delta: 0"),
                 ErrorKind::kOutOfRange);
  FindDiagnostic(error_of("beta1: 120, beta2: 480, beta3: 2025, b0: 10, alpha1: 1.5"),
                 ErrorKind::kOutOfRange);
  FindDiagnostic(error_of("beta1: 120, beta2: 480, beta3: 2025, b0: 10, initial: [1, 2]"),
                 ErrorKind::kWidthMismatch);
  NesoParameters p = PaperGains();
  p.delta = {-1.0};
  EXPECT_THROW(Neso("obs", p, 1), std::invalid_argument);
  p = PaperGains();
  p.beta2 = {1.0, 2.0, 3.0};
  EXPECT_THROW(Neso("obs", p, 2), std::invalid_argument);
}

}  // namespace
}  // namespace blockflow
