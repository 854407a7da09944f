// The three Figure 3 diagrams end to end: they run as shipped, log the
// columns the paper's comparison needs, track their references, and their
// observers estimate the true lumped disturbance (which fails if a block
// is miswired).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "blockflow/blocks/testing.h"

namespace blockflow {
namespace {

const std::string kDiagrams = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/";
const std::string kExamples = std::string(BLOCKFLOW_SOURCE_DIR) + "/examples/";
constexpr double kDeg = std::numbers::pi / 180.0;
const double kRef[3] = {57 * kDeg, -86 * kDeg, 115 * kDeg};
const double kB[3] = {1 / 0.094, 1 / 0.094, 1 / 0.086};

// Runs a diagram; `extra` names more signals to log after the diagram's own.
DiagramRun RunDiagram(const std::string& file, const LoadOptions& options = {},
                      const std::vector<std::string>& extra = {}) {
  DiagramRun r = BuiltinDiagramRun(file, options);
  for (const std::string& name : extra) r.Log(name);
  r.Run();
  return r;
}

double At(const DiagramRun& r, size_t row, const std::string& column) {
  int c = r.sink().FindColumn(column);
  EXPECT_GE(c, 0) << column;
  return r.sink().value(row, c);
}

std::vector<std::string> ExpectedColumns() {
  std::vector<std::string> c;
  for (int i = 0; i < 3; ++i) c.push_back("plant.angles[" + std::to_string(i) + "]");
  for (int i = 0; i < 3; ++i) c.push_back("ctrl.u[" + std::to_string(i) + "]");
  for (int i = 0; i < 9; ++i) c.push_back("observer.z[" + std::to_string(i) + "]");
  for (int i = 0; i < 3; ++i) c.push_back("wind.d[" + std::to_string(i) + "]");
  return c;
}

// The bound on rms(z3 - f) / rms(f). For a LESO at omega_o driven through
// the gust filter by white noise of power P, the estimation error has
// variance rho^2 P |G|_2^2 / omega_o with G(s) = (s^2 + 3s + 3)/(s + 1)^3,
// |G|_2^2 = 2.06, against Var(f) ~ rho^2 P tau_s / 2: a ratio of 0.18 at
// omega_o = 40. The gyroscopic part of f and a window of only 2.5 gust time
// constants raise it (0.21 to 0.31 measured); an observer that does not
// track at all gives 1.
constexpr double kTrackingBound = 0.5;

// RMS of (z3 - f) over RMS(f) after 2 s, per axis, where f = accel - b tau
// is the true lumped disturbance (gyroscopic coupling plus the gust).
std::array<double, 3> DisturbanceTrackingRatio(const DiagramRun& r) {
  std::array<double, 3> ratio{};
  for (int axis = 0; axis < 3; ++axis) {
    double err = 0, sig = 0;
    for (size_t row = 0; row < r.sink().num_rows(); ++row) {
      if (r.sink().times()[row] < 2.0) continue;
      const std::string i = "[" + std::to_string(axis) + "]";
      const double f = At(r, row, "plant.accel" + i) - kB[axis] * At(r, row, "rotors.tau" + i);
      const double z3 = At(r, row, "observer.z[" + std::to_string(3 * axis + 2) + "]");
      err += (z3 - f) * (z3 - f);
      sig += f * f;
    }
    ratio[axis] = std::sqrt(err / sig);
  }
  return ratio;
}

class Fig3Test : public ::testing::TestWithParam<std::string> {};

TEST_P(Fig3Test, RunsTenSecondsAndLogsThePapersColumnsAtEveryHit) {
  DiagramRun r = RunDiagram(kDiagrams + GetParam() + ".yaml");
  EXPECT_EQ(r.sink().columns(), ExpectedColumns());
  ASSERT_EQ(r.sink().num_rows(), 501u);
  for (size_t k = 0; k < r.sink().num_rows(); ++k) EXPECT_EQ(r.sink().times()[k], k * 0.02);
}

TEST_P(Fig3Test, AnglesEndWithinTwoDegreesOfTheirReferences) {
  DiagramRun r = RunDiagram(kDiagrams + GetParam() + ".yaml");
  const size_t last = r.sink().num_rows() - 1;
  for (int axis = 0; axis < 3; ++axis) {
    const double angle = At(r, last, "plant.angles[" + std::to_string(axis) + "]");
    EXPECT_LT(std::fabs(angle - kRef[axis]), 2 * kDeg) << "axis " << axis;
  }
}

TEST_P(Fig3Test, ObserverEstimatesTheTrueLumpedDisturbanceAfterTwoSeconds) {
  DiagramRun r = RunDiagram(kDiagrams + GetParam() + ".yaml", {}, {"plant.accel", "rotors.tau"});
  std::array<double, 3> ratio = DisturbanceTrackingRatio(r);
  for (int axis = 0; axis < 3; ++axis) {
    std::cout << GetParam() << " axis " << axis << ": rms(z3 - f)/rms(f) = " << ratio[axis] << "\n";
    EXPECT_LT(ratio[axis], kTrackingBound) << "axis " << axis;
  }
}

INSTANTIATE_TEST_SUITE_P(Diagrams, Fig3Test,
                         ::testing::Values("fig3_smc_leso", "fig3_smc_neso", "fig3_ladrc"));

TEST(Fig3WiringTest, AMiswiredObserverFailsTheDisturbanceCheck) {
  // The observer fed the law's output instead of the torque actually
  // applied is a subtle miswiring; a wrong nominal gain is a gross one.
  LoadOptions wrong_gain;
  wrong_gain.sets = {"observer.b=[5, 5, 5]"};
  DiagramRun r = RunDiagram(kDiagrams + "fig3_smc_leso.yaml", wrong_gain, {"plant.accel", "rotors.tau"});
  std::array<double, 3> ratio = DisturbanceTrackingRatio(r);
  for (int axis = 0; axis < 3; ++axis) {
    std::cout << "miswired axis " << axis << ": rms(z3 - f)/rms(f) = " << ratio[axis] << "\n";
    EXPECT_GT(ratio[axis], kTrackingBound) << "axis " << axis;
  }
}

TEST(Fig3WiringTest, SwappingTheControllerByOverlayEqualsTheLadrcDiagram) {
  LoadOptions overlay;
  overlay.overlay_files = {kExamples + "ladrc_ctrl.params.yaml"};
  DiagramRun swapped = RunDiagram(kDiagrams + "fig3_smc_leso.yaml", overlay);
  DiagramRun ladrc = RunDiagram(kDiagrams + "fig3_ladrc.yaml");
  ASSERT_EQ(swapped.sink().num_rows(), ladrc.sink().num_rows());
  for (size_t row = 0; row < ladrc.sink().num_rows(); ++row)
    for (size_t c = 0; c < ladrc.sink().columns().size(); ++c)
      ASSERT_EQ(swapped.sink().value(row, c), ladrc.sink().value(row, c)) << row << " " << c;
}

TEST(Fig3WiringTest, OneChannelWrittenOnceAndUsedThreeTimesMatchesTheVectorDiagram) {
  DiagramRun vector = RunDiagram(kDiagrams + "fig3_smc_leso.yaml");
  DiagramRun channels = RunDiagram(kDiagrams + "fig3_smc_leso_channels.yaml");
  ASSERT_EQ(vector.sink().num_rows(), channels.sink().num_rows());
  double worst = 0;
  for (size_t row = 0; row < vector.sink().num_rows(); ++row)
    for (int axis = 0; axis < 3; ++axis) {
      const std::string i = "[" + std::to_string(axis) + "]";
      worst = std::max(worst, std::fabs(At(vector, row, "plant.angles" + i) -
                                        At(channels, row, "plant.angles" + i)));
    }
  std::cout << "largest difference in angles: " << worst << " rad\n";
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace blockflow
