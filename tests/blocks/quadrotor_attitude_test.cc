#include "blockflow/blocks/quadrotor/quadrotor_attitude.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"
#include "blockflow/engine/context.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::Load;
using testing::LoadError;
using testing::Simulate;

using Vec = std::vector<double>;

// Distinct inertias, so that every coupling term of eq. 1 is nonzero.
constexpr double kIxx = 0.05, kIyy = 0.08, kIzz = 0.11;

std::unique_ptr<QuadrotorAttitude> Plant(Vec initial_angles = {0.0}, Vec initial_rates = {0.0},
                                         Vec scale = {1.0}) {
  return std::make_unique<QuadrotorAttitude>("plant", kIxx, kIyy, kIzz, std::move(initial_angles),
                                             std::move(initial_rates), std::move(scale));
}

// Three logged columns "block.port[0..2]", row by row.
std::vector<Vec> Rows3(const MemorySink& log, const std::string& signal) {
  std::vector<Vec> rows(log.num_rows(), Vec(3));
  for (int i = 0; i < 3; ++i) {
    const Vec column = Column(log, signal + "[" + std::to_string(i) + "]");
    for (size_t k = 0; k < rows.size(); ++k) rows[k][i] = column[k];
  }
  return rows;
}

TEST(QuadrotorAttitudeTest, AccelIsEulersEquationsWithTheScaledInertia) {
  const Vec scale = {1.2, 0.9, 1.5};
  BlockHarness h(Plant({0.0}, {0.0}, scale));
  const Vec x = {0.1, -0.2, 0.3, 1.7, -0.6, 2.2};
  const Vec tau = {0.03, -0.02, 0.01}, d = {0.4, -0.5, 0.25};
  h.SetContinuousState(x);
  h.SetInput("tau", tau);
  h.SetInput("d", d);
  const double ixx = kIxx * scale[0], iyy = kIyy * scale[1], izz = kIzz * scale[2];
  const double p = x[3], q = x[4], r = x[5];
  const Vec expected = {(iyy - izz) / ixx * q * r + tau[0] / ixx + d[0],
                        (izz - ixx) / iyy * p * r + tau[1] / iyy + d[1],
                        (ixx - iyy) / izz * p * q + tau[2] / izz + d[2]};
  const Vec accel = h.Output("accel");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(accel[i], expected[i], 1e-14 * std::fabs(expected[i]));
  EXPECT_EQ(h.Output("angles"), (Vec{0.1, -0.2, 0.3}));
  EXPECT_EQ(h.Output("rates"), (Vec{1.7, -0.6, 2.2}));
}

TEST(QuadrotorAttitudeTest, DerivativesAreTheRatesThenTheAccelOutput) {
  BlockHarness h(Plant());
  h.SetContinuousState({0.5, 0.1, -0.4, -1.1, 0.8, 1.9});
  h.SetInput("tau", {0.02, 0.05, -0.03});
  h.SetInput("d", {-0.3, 0.2, 0.7});
  const Vec xdot = h.Derivatives();
  const Vec accel = h.Output("accel");
  EXPECT_EQ(Vec(xdot.begin(), xdot.begin() + 3), (Vec{-1.1, 0.8, 1.9}));
  EXPECT_EQ(Vec(xdot.begin() + 3, xdot.end()), accel);
}

TEST(QuadrotorAttitudeTest, AccelFeedsThroughFromTauAndDButAnglesAndRatesDoNot) {
  QuadrotorAttitude plant("plant");
  const int tau = plant.FindInput("tau"), d = plant.FindInput("d");
  EXPECT_TRUE(plant.input(d).optional);
  EXPECT_FALSE(plant.input(tau).optional);
  EXPECT_TRUE(plant.output(plant.FindOutput("angles")).feedthrough.empty());
  EXPECT_TRUE(plant.output(plant.FindOutput("rates")).feedthrough.empty());
  std::vector<int> accel = plant.output(plant.FindOutput("accel")).feedthrough;
  std::sort(accel.begin(), accel.end());
  EXPECT_EQ(accel, (std::vector<int>{tau, d}));
  EXPECT_TRUE(plant.sample_time().is_continuous());
  EXPECT_EQ(plant.num_continuous_states(), 6);

  // And the values agree with the declaration: inputs move accel only.
  BlockHarness h(Plant());
  h.SetContinuousState({0.1, 0.2, 0.3, 0.4, 0.5, 0.6});
  const Vec angles = h.Output("angles"), rates = h.Output("rates"), a0 = h.Output("accel");
  h.SetInput("tau", {1.0, -2.0, 3.0});
  h.SetInput("d", {5.0, 6.0, -7.0});
  EXPECT_EQ(h.Output("angles"), angles);
  EXPECT_EQ(h.Output("rates"), rates);
  const Vec a1 = h.Output("accel");
  for (int i = 0; i < 3; ++i) EXPECT_NE(a1[i], a0[i]);
}

TEST(QuadrotorAttitudeTest, StartsAtItsInitialParametersAndARunMayOverrideThem) {
  BlockHarness h(Plant({0.1, -0.2, 0.3}, {1.0}));
  EXPECT_EQ(h.ContinuousState(), (Vec{0.1, -0.2, 0.3, 1.0, 1.0, 1.0}));
  Context& c = h.context();
  const int b = c.diagram().FindBlock("plant");
  const int rates = h.block().FindParameter("initial_rates");
  ASSERT_GE(rates, 0);
  const Vec override_rates = {-0.5, 0.25, 2.0};
  c.SetParameter(b, rates, override_rates);
  c.ResetState();
  EXPECT_EQ(h.ContinuousState(), (Vec{0.1, -0.2, 0.3, -0.5, 0.25, 2.0}));
}

TEST(QuadrotorAttitudeTest, LoaderConvertsUnitsOfInertiaAndInitialAngles) {
  LoadedDiagram d = Load(R"(
file_format: 1
blocks:
  zero:  {type: constant, value: [0, 0, 0]}
  plant: {type: quadrotor_attitude, Ixx: "940 g*m^2", initial_angles: ["10 deg", 0, "-1 rad"],
          initial_rates: "90 deg/s"}
connections:
  - zero.y -> plant.tau
)");
  const int b = d.diagram->FindBlock("plant");
  std::unique_ptr<Context> c = d.diagram->CreateContext();
  EXPECT_NEAR(c->parameter(b, d.diagram->block(b).FindParameter("Ixx"))[0], 0.94, 1e-15);
  const BlockLayout& l = d.diagram->layout(b);
  const Vec x(c->continuous_state().begin() + l.x_offset,
              c->continuous_state().begin() + l.x_offset + 6);
  const double pi = std::numbers::pi;
  EXPECT_NEAR(x[0], 10.0 * pi / 180.0, 1e-15);
  EXPECT_EQ(x[1], 0.0);
  EXPECT_EQ(x[2], -1.0);
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(x[i], pi / 2.0, 1e-15);
}

// A torque-free run with nonzero rates on all three axes.
std::string TorqueFree(const std::string& inertia) {
  return R"(
file_format: 1
t_end: 5
log_dt: 0.01
solver: {rtol: 1e-10, atol: 1e-12}
blocks:
  zero:  {type: constant, value: [0, 0, 0]}
  plant: {type: quadrotor_attitude, )" + inertia + R"(, initial_rates: [1.5, -0.8, 2.0]}
connections:
  - zero.y -> plant.tau
log: [plant.rates]
)";
}

// Kinetic energy 1/2 sum I w^2 and |angular momentum|^2 = sum (I w)^2 are
// both invariants of these equations: dE/dt = p q r [(Iyy - Izz) + (Izz -
// Ixx) + (Ixx - Iyy)] = 0 and d|L|^2/dt / 2 = p q r [Ixx (Iyy - Izz) + Iyy
// (Izz - Ixx) + Izz (Ixx - Iyy)] = 0, so any wrong sign breaks one of them.
void ExpectTorqueFreeInvariants(const std::string& inertia, double ixx, double iyy, double izz) {
  auto log = Simulate(TorqueFree(inertia));
  const std::vector<Vec> w = Rows3(*log, "plant.rates");
  ASSERT_GT(w.size(), 400u);
  auto energy = [&](const Vec& r) {
    return 0.5 * (ixx * r[0] * r[0] + iyy * r[1] * r[1] + izz * r[2] * r[2]);
  };
  auto momentum2 = [&](const Vec& r) {
    return ixx * ixx * r[0] * r[0] + iyy * iyy * r[1] * r[1] + izz * izz * r[2] * r[2];
  };
  const double e0 = energy(w[0]), l0 = momentum2(w[0]);
  double worst_e = 0.0, worst_l = 0.0, change = 0.0;
  for (const Vec& r : w) {
    worst_e = std::max(worst_e, std::fabs(energy(r) - e0) / e0);
    worst_l = std::max(worst_l, std::fabs(momentum2(r) - l0) / l0);
    change = std::max(change, std::fabs(r[0] - w[0][0]) + std::fabs(r[1] - w[0][1]));
  }
  EXPECT_LT(worst_e, 1e-8);
  EXPECT_LT(worst_l, 1e-8);
  EXPECT_GT(change, 0.1);  // the coupling is at work: the rates do change
}

TEST(QuadrotorAttitudeTest, KineticEnergyIsConservedWithoutTorqueForDistinctInertias) {
  ExpectTorqueFreeInvariants("Ixx: 0.05, Iyy: 0.08, Izz: 0.11", kIxx, kIyy, kIzz);
}

TEST(QuadrotorAttitudeTest, KineticEnergyIsConservedWithoutTorqueForTheAirframeOfTable1) {
  ExpectTorqueFreeInvariants("Ixx: 0.094", 0.094, 0.094, 0.086);
}

// A constant torque from rest; `extra` adds parameters and wires.
std::unique_ptr<MemorySink> ConstantTorque(const std::string& tau, const std::string& plant,
                                           const std::string& extra = "") {
  return Simulate(R"(
file_format: 1
t_end: 2
log_dt: 0.05
solver: {rtol: 1e-10, atol: 1e-12}
blocks:
  torque: {type: constant, value: )" + tau + R"(}
  plant:  {type: quadrotor_attitude)" + plant + R"(}
)" + extra + R"(
connections:
  - torque.y -> plant.tau
)" + (extra.empty() ? "" : "  - dist.y -> plant.d\n") + R"(
log: [plant.angles, plant.rates, plant.accel]
)");
}

TEST(QuadrotorAttitudeTest, PureRollTorqueFromRestGivesPhiEqualsTauTSquaredOver2Ixx) {
  const double tau = 0.05, ixx = 0.094;
  auto log = ConstantTorque("[0.05, 0, 0]", "");
  const std::vector<Vec> angles = Rows3(*log, "plant.angles");
  const std::vector<Vec> rates = Rows3(*log, "plant.rates");
  const std::vector<Vec> accel = Rows3(*log, "plant.accel");
  ASSERT_EQ(log->times().back(), 2.0);
  for (size_t k = 0; k < angles.size(); ++k) {
    const double t = log->times()[k];
    EXPECT_NEAR(angles[k][0], tau * t * t / (2.0 * ixx), 1e-9);
    EXPECT_NEAR(rates[k][0], tau * t / ixx, 1e-9);
    EXPECT_DOUBLE_EQ(accel[k][0], tau / ixx);
    for (int i = 1; i < 3; ++i) {
      EXPECT_NEAR(angles[k][i], 0.0, 1e-14);
      EXPECT_NEAR(accel[k][i], 0.0, 1e-14);
    }
  }
}

TEST(QuadrotorAttitudeTest, InertiaScaleChangesTheTrueInertiaOfThePlant) {
  // Nominal inertias with scale [2, 0.5, 4]: roll alone from rest follows
  // the parabola of the true Ixx; torques on all axes (coupled once the
  // rates grow) give tau / (I scale) at t = 0, from rest.
  auto roll = ConstantTorque("[0.05, 0, 0]", ", inertia_scale: [2, 0.5, 4]");
  const std::vector<Vec> angles = Rows3(*roll, "plant.angles");
  for (size_t k = 0; k < angles.size(); ++k) {
    const double t = roll->times()[k];
    EXPECT_NEAR(angles[k][0], 0.05 * t * t / (2.0 * 0.094 * 2.0), 1e-9);
  }
  auto all = ConstantTorque("[0.05, -0.02, 0.01]", ", inertia_scale: [2, 0.5, 4]");
  const Vec a0 = Rows3(*all, "plant.accel")[0];
  EXPECT_DOUBLE_EQ(a0[0], 0.05 / (0.094 * 2.0));
  EXPECT_DOUBLE_EQ(a0[1], -0.02 / (0.094 * 0.5));
  EXPECT_DOUBLE_EQ(a0[2], 0.01 / (0.086 * 4.0));
}

TEST(QuadrotorAttitudeTest, InertiaScaleOverriddenInTheContextChangesTheAccel) {
  // A Monte Carlo run over inertia_scale overrides it without rebuilding.
  BlockHarness h(Plant());
  h.SetContinuousState({0.0, 0.0, 0.0, 0.7, -0.4, 1.3});
  h.SetInput("tau", {0.02, 0.03, -0.01});
  const Vec nominal = h.Output("accel");
  Context& c = h.context();
  c.SetParameter(c.diagram().FindBlock("plant"), h.block().FindParameter("inertia_scale"),
                 Vec{1.3, 0.8, 1.1});
  BlockHarness reference(Plant({0.0}, {0.0}, {1.3, 0.8, 1.1}));
  reference.SetContinuousState({0.0, 0.0, 0.0, 0.7, -0.4, 1.3});
  reference.SetInput("tau", {0.02, 0.03, -0.01});
  const Vec scaled = h.Output("accel");
  EXPECT_EQ(scaled, reference.Output("accel"));
  for (int i = 0; i < 3; ++i) EXPECT_NE(scaled[i], nominal[i]);
}

TEST(QuadrotorAttitudeTest, UnconnectedDisturbanceReadsZeroAndAConnectedOneAddsToAccel) {
  const std::string tau = "[0.05, -0.03, 0.02]";
  auto open = ConstantTorque(tau, "");
  const Vec a_open = Rows3(*open, "plant.accel")[0];
  EXPECT_EQ(a_open[0], 0.05 / 0.094);
  EXPECT_EQ(a_open[1], -0.03 / 0.094);
  EXPECT_EQ(a_open[2], 0.02 / 0.086);
  auto zero = ConstantTorque(tau, "", "  dist:   {type: constant, value: [0, 0, 0]}");
  EXPECT_EQ(Rows3(*zero, "plant.angles").back(), Rows3(*open, "plant.angles").back());
  auto pushed = ConstantTorque(tau, "", "  dist:   {type: constant, value: [0.3, -0.2, 0.1]}");
  const Vec a_pushed = Rows3(*pushed, "plant.accel")[0];
  EXPECT_DOUBLE_EQ(a_pushed[0], 0.05 / 0.094 + 0.3);
  EXPECT_DOUBLE_EQ(a_pushed[1], -0.03 / 0.094 - 0.2);
  EXPECT_DOUBLE_EQ(a_pushed[2], 0.02 / 0.086 + 0.1);
}

TEST(QuadrotorAttitudeTest, AccelEqualsTheDerivativeOfTheLoggedRates) {
  // Coupled motion under torque and disturbance; a fourth-order central
  // difference of the logged rates (h = 1 ms, truncation ~ h^4/30 rate^(5),
  // solver error ~ 1e-10 / h) is the accel.
  auto log = Simulate(R"(
file_format: 1
t_end: 2
log_dt: 0.001
solver: {rtol: 1e-11, atol: 1e-13}
blocks:
  torque: {type: constant, value: [0.02, -0.01, 0.015]}
  dist:   {type: sine, width: 3, amplitude: [0.5, 0.2, 0.3], frequency: 1}
  plant:  {type: quadrotor_attitude, Ixx: 0.05, Iyy: 0.08, Izz: 0.11,
           initial_rates: [1.5, -0.8, 2.0]}
connections:
  - torque.y -> plant.tau
  - dist.y -> plant.d
log: [plant.rates, plant.accel]
)");
  const std::vector<Vec> rates = Rows3(*log, "plant.rates");
  const std::vector<Vec> accel = Rows3(*log, "plant.accel");
  const std::vector<double>& t = log->times();
  double worst = 0.0, largest = 0.0;
  const double h = 0.001;
  ASSERT_NEAR(t[1] - t[0], h, 1e-15);
  for (size_t k = 2; k + 2 < rates.size(); ++k)
    for (int i = 0; i < 3; ++i) {
      const double numeric = (rates[k - 2][i] - 8.0 * rates[k - 1][i] + 8.0 * rates[k + 1][i] -
                              rates[k + 2][i]) / (12.0 * h);
      worst = std::max(worst, std::fabs(numeric - accel[k][i]));
      largest = std::max(largest, std::fabs(accel[k][i]));
    }
  EXPECT_GT(largest, 1.0);
  EXPECT_LT(worst, 1e-7);
}

TEST(QuadrotorAttitudeTest, LoaderRejectsANonPositiveInertiaAndWrongSizedVectors) {
  auto diagram = [](const std::string& params) {
    return "file_format: 1\nblocks:\n  zero:  {type: constant, value: [0, 0, 0]}\n"
           "  plant: {type: quadrotor_attitude, " + params + "}\n"
           "connections:\n  - zero.y -> plant.tau\n";
  };
  const InputError e = LoadError(diagram("Izz: 0"));
  const Diagnostic* d = FindDiagnostic(e, ErrorKind::kOutOfRange);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->loc.line, 4);
  EXPECT_TRUE(FindDiagnostic(LoadError(diagram("inertia_scale: [1, -1, 1]")),
                             ErrorKind::kOutOfRange));
  EXPECT_TRUE(FindDiagnostic(LoadError(diagram("initial_angles: [0.1, 0.2]")),
                             ErrorKind::kWidthMismatch));
  EXPECT_TRUE(FindDiagnostic(LoadError(diagram("initial_rates: \"3 m/s\"")), ErrorKind::kBadUnit));
  EXPECT_THROW(QuadrotorAttitude("p", 0.094, -1.0), std::invalid_argument);
  EXPECT_THROW(QuadrotorAttitude("p", 0.094, 0.094, 0.086, {0.0, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace blockflow
