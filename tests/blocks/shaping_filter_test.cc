#include "blockflow/blocks/quadrotor/shaping_filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/block_harness.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

TEST(ShapingFilterTest, DerivativeIsEquationTwo) {
  BlockHarness h(std::make_unique<ShapingFilter>("w", std::vector<double>{3.2, 2.0},
                                                  std::vector<double>{0.5, 0.25},
                                                  std::vector<double>{0.0, 0.0}));
  h.SetContinuousState({0.4, -1.0});
  h.SetInput("q", {2.0, 3.0});
  std::vector<double> d = h.Derivatives();
  EXPECT_DOUBLE_EQ(d[0], -0.4 / 3.2 + 0.5 * 2.0);
  EXPECT_DOUBLE_EQ(d[1], 1.0 / 2.0 + 0.25 * 3.0);
  EXPECT_EQ(h.Output("d"), (std::vector<double>{0.4, -1.0}));
  EXPECT_TRUE(h.block().output(0).feedthrough.empty());
}

TEST(ShapingFilterTest, ConstantInputGivesTheFirstOrderStepResponse) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagramFromString(
      "file_format: 1\nt_end: 5\nsolver: {rtol: 1e-10, atol: 1e-12}\nblocks:\n"
      "  q: {type: constant, value: 2}\n  w: {type: shaping_filter, tau_s: 1.5, rho: 0.5, d0: 1}\n"
      "connections: [q.y -> w.q]\nlog: {signals: [w.d], log_dt: 0.5}\n",
      "sf.yaml", registry);
  MemorySink s;
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &s);
  sim.Run();
  // d = d_inf + (d0 - d_inf) exp(-t / tau_s), d_inf = rho q tau_s = 1.5.
  for (size_t r = 0; r < s.num_rows(); ++r)
    EXPECT_NEAR(s.value(r, 0), 1.5 + (1.0 - 1.5) * std::exp(-s.times()[r] / 1.5), 1e-8);
}

// Driven by band-limited white noise of power P, the stationary variance of
// d is rho^2 P tau_s / 2. ode4 with h = Tn integrates each held noise value
// with one RK4 step, whose error for this linear filter is O((Tn/tau_s)^5),
// negligible; the exact variance of the sampled process,
// rho^2 tau_s^2 P tanh(Tn / (2 tau_s)) / Tn, differs from rho^2 P tau_s / 2 by
// 3e-6 relative here.
TEST(ShapingFilterTest, StationaryVarianceIsRhoSquaredPowerTauOverTwo) {
  const int channels = 20;
  const double tau_s = 3.2, rho = 0.5, power = 1.0, t_end = 4000.0, log_dt = 1.0;
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagramFromString(
      "file_format: 1\nt_end: " + std::to_string(t_end) +
          "\nsolver: {type: ode4, h: 0.02}\nblocks:\n"
          "  noise: {type: band_limited_noise, width: " + std::to_string(channels) +
          ", seed: 7, power: 1}\n  wind: {type: shaping_filter, tau_s: 3.2, rho: 0.5}\n"
          "connections: [noise.y -> wind.q]\nlog: {signals: [wind.d], log_dt: 1}\n",
      "sf.yaml", registry);
  MemorySink s;
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &s);
  sim.Run();
  // Skip the first 10 tau_s (the filter starts at 0).
  double sum = 0, sq = 0;
  size_t n = 0;
  for (size_t r = 0; r < s.num_rows(); ++r) {
    if (s.times()[r] < 10 * tau_s) continue;
    for (int ch = 0; ch < channels; ++ch, ++n) {
      sum += s.value(r, ch);
      sq += s.value(r, ch) * s.value(r, ch);
    }
  }
  const double expected = rho * rho * power * tau_s / 2.0;
  const double mean = sum / n, var = sq / n - mean * mean;
  // Samples 1 s apart are correlated with a = exp(-1 / tau_s); the standard
  // error of a sample variance of such an AR(1) process is
  // sqrt(2 (1 + a^2) / ((1 - a^2) N)) relative, and of its mean
  // sqrt(var (1 + a) / ((1 - a) N)). Allow 4 of them.
  const double a = std::exp(-log_dt / tau_s);
  const double se_var = std::sqrt(2.0 * (1 + a * a) / ((1 - a * a) * n));
  const double se_mean = std::sqrt(expected * (1 + a) / ((1 - a) * n));
  EXPECT_NEAR(var / expected, 1.0, 4.0 * se_var) << "n = " << n << ", se = " << se_var;
  EXPECT_NEAR(mean, 0.0, 4.0 * se_mean);
}

}  // namespace
}  // namespace blockflow
