#include "blockflow/blocks/quadrotor/mixer.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "block_test_util.h"
#include "blockflow/blocks/quadrotor/rotors.h"
#include "blockflow/engine/block_harness.h"
#include "blockflow/engine/random.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;

using Vec = std::vector<double>;

// Table 1.
constexpr double kL = 0.2, kThrust = 2.5e-5, kMoment = 1.2e-6, kMass = 1.923, kG = 9.8;

// The allocation matrix of docs/paper_blocks.md#mixer: U = M w.
Eigen::Matrix4d Allocation() {
  const double lk = kL * kThrust;
  Eigen::Matrix4d m;
  m << kThrust, kThrust, kThrust, kThrust,  //
      0.0, -lk, 0.0, lk,                    //
      -lk, 0.0, lk, 0.0,                    //
      -kMoment, kMoment, -kMoment, kMoment;
  return m;
}

// w = M^-1 U, by Eigen, independently of the mixer's closed form.
Eigen::Vector4d SolveForSquaredSpeeds(const Vec& u) {
  return Allocation().fullPivLu().solve(Eigen::Vector4d(u[0], u[1], u[2], u[3]));
}

Vec MixerOutput(std::unique_ptr<Mixer> mixer, const Vec& u) {
  BlockHarness h(std::move(mixer));
  h.SetInput("U", u);
  return h.Output("omega");
}

Vec RotorsOutput(const Vec& omega, const std::string& port) {
  BlockHarness h(std::make_unique<Rotors>("rotors", kL, kThrust, kMoment));
  h.SetInput("omega", omega);
  return h.Output(port);
}

// A command near hover, inside the rotor limits: torques of either sign
// bounded away from zero, so that a relative tolerance is meaningful.
Vec RandomFeasibleCommand(PortableRandom& rng) {
  auto signed_between = [&](double lo, double hi) {
    const double magnitude = lo + (hi - lo) * rng.Uniform();
    return rng.Uniform() < 0.5 ? -magnitude : magnitude;
  };
  return {kMass * kG * (0.8 + 0.4 * rng.Uniform()), signed_between(0.02, 0.3),
          signed_between(0.02, 0.3), signed_between(0.005, 0.05)};
}

TEST(MixerTest, MixerClosedFormEqualsEigensSolveOfTheAllocationMatrix) {
  PortableRandom rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec u = RandomFeasibleCommand(rng);
    const Eigen::Vector4d w = SolveForSquaredSpeeds(u);
    const Vec omega = MixerOutput(std::make_unique<Mixer>("mixer"), u);
    for (int i = 0; i < 4; ++i) {
      ASSERT_GT(w[i], 0.0);
      ASSERT_LT(w[i], 1000.0 * 1000.0);  // inside the limits, so not clamped
      EXPECT_NEAR(omega[i] * omega[i], w[i], 1e-12 * w[i]) << "trial " << trial << " rotor " << i;
    }
  }
}

TEST(MixerTest, MixerThenRotorsIsTheIdentityOnUInsideTheLimits) {
  PortableRandom rng(2024);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec u = RandomFeasibleCommand(rng);
    const Vec back = RotorsOutput(MixerOutput(std::make_unique<Mixer>("mixer"), u), "U");
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(back[i], u[i], 1e-12 * std::fabs(u[i])) << "trial " << trial << " U" << i + 1;
  }
}

TEST(MixerTest, HoverWithoutTorqueSpinsEveryRotorAlikeAndGivesExactlyZeroTorque) {
  const Vec u = {kMass * kG, 0.0, 0.0, 0.0};
  const Vec omega = MixerOutput(std::make_unique<Mixer>("mixer"), u);
  const double hover = std::sqrt(kMass * kG / (4.0 * kThrust));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(omega[i], hover, 1e-12 * hover);
  EXPECT_EQ(omega[0], omega[1]);
  EXPECT_EQ(omega[1], omega[2]);
  EXPECT_EQ(omega[2], omega[3]);
  EXPECT_EQ(RotorsOutput(omega, "tau"), (Vec{0.0, 0.0, 0.0}));
}

TEST(MixerTest, MixerClampsRotorsThatWouldTurnBackwardsToOmegaMin) {
  // A roll torque of 4 N*m at hover needs w2 < 0.
  const Vec u = {kMass * kG, 4.0, 0.0, 0.0};
  const Eigen::Vector4d w = SolveForSquaredSpeeds(u);
  ASSERT_LT(w[1], 0.0);
  const Vec omega = MixerOutput(std::make_unique<Mixer>("mixer"), u);
  EXPECT_EQ(omega[1], 0.0);
  for (int i : {0, 2, 3}) EXPECT_NEAR(omega[i], std::sqrt(w[i]), 1e-12 * std::sqrt(w[i]));
}

TEST(MixerTest, MixerClampsToExactlyOmegaMinAndOmegaMaxAndRotorsGiveTheTorquesOfTheClampedSpeeds) {
  const double omega_min = 123.4, omega_max = 500.0;
  const Vec u = {kMass * kG, 1.8, 0.05, 0.01};  // needs rotor 2 below 123.4, rotor 4 above 500
  const Eigen::Vector4d w = SolveForSquaredSpeeds(u);
  ASSERT_LT(w[1], omega_min * omega_min);
  ASSERT_GT(w[3], omega_max * omega_max);
  const Vec omega = MixerOutput(
      std::make_unique<Mixer>("mixer", kL, kThrust, kMoment, omega_min, omega_max), u);
  EXPECT_EQ(omega[1], omega_min);
  EXPECT_EQ(omega[3], omega_max);
  for (int i : {0, 2}) {
    ASSERT_GT(w[i], omega_min * omega_min);
    ASSERT_LT(w[i], omega_max * omega_max);
    EXPECT_NEAR(omega[i], std::sqrt(w[i]), 1e-12 * std::sqrt(w[i]));
  }

  // The torques the clamped speeds produce, from Eigen's w and the limits.
  const double w1 = w[0], w2 = omega_min * omega_min, w3 = w[2], w4 = omega_max * omega_max;
  const Vec expected = {kL * kThrust * (w4 - w2), kL * kThrust * (w3 - w1),
                        kMoment * (w2 + w4 - w1 - w3)};
  const Vec tau = RotorsOutput(omega, "tau");
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(tau[i], expected[i], 1e-10 * std::fabs(expected[i])) << "axis " << i;
  // Rotors 2 and 4 are clamped: roll and yaw differ from the command, while
  // pitch (rotors 1 and 3 only) is still the one commanded.
  EXPECT_GT(std::fabs(tau[0] - u[1]), 0.01 * u[1]);
  EXPECT_GT(std::fabs(tau[2] - u[3]), 0.01 * u[3]);
  EXPECT_NEAR(tau[1], u[2], 1e-10 * u[2]);
  EXPECT_NEAR(RotorsOutput(omega, "U")[0], kThrust * (w1 + w2 + w3 + w4), 1e-12 * u[0]);
}

TEST(MixerTest, MixerFeedsThroughFromUAndInheritsItsSampleTime) {
  Mixer mixer("mixer");
  ASSERT_EQ(mixer.num_inputs(), 1);
  ASSERT_EQ(mixer.num_outputs(), 1);
  EXPECT_EQ(mixer.input(0).width, 4);
  EXPECT_EQ(mixer.output(0).width, 4);
  EXPECT_EQ(mixer.output(0).feedthrough, (std::vector<int>{0}));
  EXPECT_EQ(mixer.sample_time().kind, SampleTime::Kind::kInherited);
  EXPECT_EQ(mixer.num_continuous_states(), 0);
  EXPECT_EQ(mixer.num_discrete_states(), 0);
}

TEST(MixerTest, MixerRejectsOmegaMinNotBelowOmegaMax) {
  EXPECT_THROW(Mixer("m", kL, kThrust, kMoment, 500.0, 500.0), std::invalid_argument);
  EXPECT_THROW(Mixer("m", kL, kThrust, kMoment, -1.0, 500.0), std::invalid_argument);
  InputError e = LoadError(R"(
file_format: 1
blocks:
  u:     {type: constant, value: [18, 0, 0, 0]}
  mixer: {type: mixer, omega_min: "600 rad/s", omega_max: "3000 rpm"}
connections:
  - u.y -> mixer.U
)");
  const Diagnostic* d = FindDiagnostic(e, ErrorKind::kOutOfRange);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->loc.line, 5);
}

// Figure 3's allocation chain through the loader: thrust m g and a torque
// command, muxed, mixed and turned back into U by the rotors.
std::unique_ptr<MemorySink> Chain(const std::string& torque, const std::string& mixer) {
  return Simulate(R"(
file_format: 1
t_end: 0.1
log_dt: 0.1
parameters: {m: 1.923, g: 9.8}
blocks:
  thrust: {type: constant, value: "= m * g"}
  torque: {type: constant, value: )" + torque + R"(}
  mux:    {type: mux, widths: [1, 3]}
  mixer:  {type: mixer, l: 0.2, kT: 2.5e-5, kM: 1.2e-6)" + mixer + R"(}
  rotors: {type: rotors, l: 0.2, kT: 2.5e-5, kM: 1.2e-6}
connections:
  - thrust.y -> mux.u0
  - torque.y -> mux.u1
  - mux.y -> mixer.U
  - mixer.omega -> rotors.omega
log: [mixer.omega, rotors.U, rotors.tau]
)");
}

TEST(MixerTest, DiagramMixerAndRotorsReturnTheCommandedThrustAndTorques) {
  auto log = Chain("[0.1, -0.05, 0.02]", R"(, omega_max: "1000 rad/s")");
  const Vec u = {kMass * kG, 0.1, -0.05, 0.02};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(Column(*log, "rotors.U[" + std::to_string(i) + "]")[0], u[i],
                1e-12 * std::fabs(u[i]));
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(Column(*log, "rotors.tau[" + std::to_string(i) + "]")[0],
              Column(*log, "rotors.U[" + std::to_string(i + 1) + "]")[0]);
}

TEST(MixerTest, DiagramOmegaMaxInRpmClampsEveryRotorAtHover) {
  // Hover needs about 434 rad/s per rotor; 3000 rpm is 100 pi rad/s.
  auto log = Chain("[0, 0, 0]", R"(, omega_max: "3000 rpm")");
  const double limit = 3000.0 * 2.0 * std::numbers::pi / 60.0;
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(Column(*log, "mixer.omega[" + std::to_string(i) + "]")[0], limit, 1e-12 * limit);
  EXPECT_NEAR(Column(*log, "rotors.U[0]")[0], 4.0 * kThrust * limit * limit, 1e-12);
}

TEST(MixerTest, DiagramChainIntoThePlantAppliesTheCommandedRollTorque) {
  // Figure 3 open loop: hover thrust and a roll torque, mixed, turned back
  // into torque by the rotors and applied to the plant from rest, so
  // phi = tau t^2 / (2 Ixx) while pitch and yaw stay at rest.
  auto log = Simulate(R"(
file_format: 1
t_end: 1
log_dt: 0.1
solver: {rtol: 1e-10, atol: 1e-12}
parameters: {m: 1.923, g: 9.8}
blocks:
  thrust: {type: constant, value: "= m * g"}
  torque: {type: constant, value: [0.04, 0, 0]}
  mux:    {type: mux, widths: [1, 3]}
  mixer:  {type: mixer, omega_max: "1000 rad/s"}
  rotors: {type: rotors}
  plant:  {type: quadrotor_attitude, Ixx: 0.094, Iyy: 0.094, Izz: 0.086}
connections:
  - thrust.y -> mux.u0
  - torque.y -> mux.u1
  - mux.y -> mixer.U
  - mixer.omega -> rotors.omega
  - rotors.tau -> plant.tau
log: [plant.angles]
)");
  ASSERT_EQ(log->num_rows(), 11u);
  for (size_t k = 0; k < log->num_rows(); ++k) {
    const double t = log->times()[k];
    EXPECT_NEAR(Column(*log, "plant.angles[0]")[k], 0.04 * t * t / (2.0 * 0.094), 1e-9);
    EXPECT_NEAR(Column(*log, "plant.angles[1]")[k], 0.0, 1e-12);
    EXPECT_NEAR(Column(*log, "plant.angles[2]")[k], 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace blockflow
