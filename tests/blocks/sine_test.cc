#include "blockflow/blocks/sources/sine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"
#include "blockflow/engine/context.h"

namespace blockflow {
namespace {

using std::numbers::pi;
using testing::Column;
using testing::Load;
using testing::Simulate;

std::unique_ptr<Sine> MakeSine(std::vector<double> amplitude, std::vector<double> frequency,
                               std::vector<double> phase, std::vector<double> bias) {
  return std::make_unique<Sine>("wave", std::move(amplitude), std::move(frequency),
                                std::move(phase), std::move(bias));
}

TEST(SineTest, SinePeaksAtAQuarterPeriodAndCrossesBiasAtHalfPeriod) {
  BlockHarness h(MakeSine({2.0}, {0.5}, {0.0}, {1.0}));
  h.SetTime(0.0);
  EXPECT_NEAR(h.Output("y")[0], 1.0, 1e-15);
  h.SetTime(0.5);  // a quarter of the 2 s period
  EXPECT_NEAR(h.Output("y")[0], 3.0, 1e-15);
  EXPECT_NEAR(h.Output("ydot")[0], 0.0, 1e-15);
  h.SetTime(1.0);
  EXPECT_NEAR(h.Output("y")[0], 1.0, 1e-15);
  EXPECT_NEAR(h.Output("ydot")[0], -2.0 * pi, 1e-14);  // A w cos(pi)
  h.SetTime(1.5);
  EXPECT_NEAR(h.Output("y")[0], -1.0, 1e-15);
}

TEST(SineTest, SinePhaseShiftsTheWave) {
  // sin(w t + pi/2) = cos(w t).
  BlockHarness h(MakeSine({1.0}, {3.0}, {pi / 2}, {0.0}));
  for (double t : {0.0, 0.01, 0.2, 1.3}) {
    h.SetTime(t);
    EXPECT_NEAR(h.Output("y")[0], std::cos(2 * pi * 3.0 * t), 1e-14) << t;
  }
}

TEST(SineTest, SineDerivativesMatchCentralDifferences) {
  BlockHarness h(MakeSine({1.5, -0.7}, {0.8, 2.5}, {0.3, -1.0}, {0.2, 4.0}));
  const double step = 1e-5;
  for (double t : {0.0, 0.37, 1.9}) {
    h.SetTime(t + step);
    std::vector<double> y_plus = h.Output("y"), ydot_plus = h.Output("ydot");
    h.SetTime(t - step);
    std::vector<double> y_minus = h.Output("y"), ydot_minus = h.Output("ydot");
    h.SetTime(t);
    std::vector<double> ydot = h.Output("ydot"), yddot = h.Output("yddot");
    for (int i = 0; i < 2; ++i) {
      const double scale = 1.0 + std::fabs(yddot[i]);
      EXPECT_NEAR(ydot[i], (y_plus[i] - y_minus[i]) / (2 * step), 1e-7 * scale);
      EXPECT_NEAR(yddot[i], (ydot_plus[i] - ydot_minus[i]) / (2 * step), 1e-6 * scale);
    }
  }
}

TEST(SineTest, SineSecondDerivativeIsMinusOmegaSquaredTimesTheDeviation) {
  const double f = 1.7, bias = -2.0;
  BlockHarness h(MakeSine({0.9}, {f}, {0.4}, {bias}));
  const double w = 2 * pi * f;
  for (double t : {0.05, 0.5, 2.2}) {
    h.SetTime(t);
    EXPECT_NEAR(h.Output("yddot")[0], -w * w * (h.Output("y")[0] - bias), 1e-12);
  }
}

TEST(SineTest, SineChannelsUseTheirOwnParametersAndScalarsAreBroadcast) {
  BlockHarness h(MakeSine({1.0, 2.0, 3.0}, {1.0}, {0.0}, {0.0, 0.0, 10.0}));
  EXPECT_EQ(h.block().output(0).width, 3);
  h.SetTime(0.25);
  EXPECT_NEAR(h.Output("y")[0], 1.0, 1e-15);
  EXPECT_NEAR(h.Output("y")[1], 2.0, 1e-15);
  EXPECT_NEAR(h.Output("y")[2], 13.0, 1e-15);
  EXPECT_THROW(MakeSine({1.0, 2.0}, {1.0, 2.0, 3.0}, {0.0}, {0.0}), std::invalid_argument);
}

TEST(SineTest, SineParametersWithUnitsAreConvertedToSI) {
  LoadedDiagram d = Load(R"(
file_format: 1
blocks:
  wave: {type: sine, amplitude: "10 deg", frequency: "2 kHz", phase: "90 deg"}
)");
  const Block& b = d.diagram->block(d.diagram->FindBlock("wave"));
  EXPECT_NEAR(b.parameter(b.FindParameter("amplitude")).value[0], pi / 18, 1e-15);
  EXPECT_EQ(b.parameter(b.FindParameter("frequency")).value[0], 2000.0);
  EXPECT_NEAR(b.parameter(b.FindParameter("phase")).value[0], pi / 2, 1e-15);
  EXPECT_TRUE(b.sample_time().is_continuous());
}

TEST(SineTest, SineAmplitudeCanBeOverriddenFromTheContext) {
  BlockHarness h(MakeSine({1.0}, {1.0}, {0.0}, {0.0}));
  const std::vector<double> amplitude{4.0};
  h.context().SetParameter(h.context().diagram().FindBlock("wave"),
                           h.block().FindParameter("amplitude"), amplitude);
  h.SetTime(0.25);
  EXPECT_NEAR(h.Output("y")[0], 4.0, 1e-15);
}

TEST(SineTest, IntegratedSineIsOneMinusCosine) {
  // integral of A sin(w t) from 0 is (A / w) (1 - cos(w t)).
  auto log = Simulate(R"(
file_format: 1
t_end: 2
log_dt: 0.05
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  wave: {type: sine, amplitude: 3, frequency: 0.75}
  int:  {type: integrator}
connections:
  - wave.y -> int.u
log: [int.y]
)");
  const double w = 2 * pi * 0.75;
  const std::vector<double> y = Column(*log, "int.y[0]");
  ASSERT_EQ(y.size(), 41u);
  for (size_t k = 0; k < y.size(); ++k) {
    const double t = log->times()[k];
    EXPECT_NEAR(y[k], 3.0 / w * (1.0 - std::cos(w * t)), 1e-7) << t;
  }
}

}  // namespace
}  // namespace blockflow
