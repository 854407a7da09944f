// CVODE BDF on Robertson's stiff chemical kinetics problem:
//
//   y1' = -0.04 y1 + 1e4 y2 y3
//   y2' =  0.04 y1 - 1e4 y2 y3 - 3e7 y2^2
//   y3' =                        3e7 y2^2,      y(0) = (1, 0, 0),
//
// against two published references: the output of SUNDIALS' own example
// cvRoberts_dns (examples/cvode/serial/cvRoberts_dns.out: rtol 1e-4,
// atol (1e-8, 1e-14, 1e-6), outputs at t = 0.4 * 10^k), and the reference
// solution at t = 1e11 of the Test Set for IVP Solvers (Mazzia and
// Magherini, problem ROBER).
//
// SolverConfig has a scalar atol. CVODE weighs component i of its state
// by 1 / (rtol |z_i| + atol). Integrating the scaled variables
// z_i = y_i / s_i with the scalar atol a, an error e in y_i is e / s_i in
// z_i, weighted e / (rtol |y_i| + a s_i): exactly the vector tolerance
// atol_i = a s_i. With a = 1e-8 and s = (1, 1e-6, 100) that is the
// example's (1e-8, 1e-14, 1e-6).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "blockflow/solvers/ode_system.h"
#include "blockflow/solvers/solver_config.h"

namespace blockflow {
namespace {

class ScaledRobertson final : public OdeSystem {
 public:
  static constexpr std::array<double, 3> kScale = {1.0, 1e-6, 100.0};

  int size() const override { return 3; }
  void CalcRhs(double, const double* z, double* zdot) override {
    const double y1 = z[0] * kScale[0], y2 = z[1] * kScale[1], y3 = z[2] * kScale[2];
    const double r1 = 0.04 * y1, r2 = 1e4 * y2 * y3, r3 = 3e7 * y2 * y2;
    zdot[0] = (-r1 + r2) / kScale[0];
    zdot[1] = (r1 - r2 - r3) / kScale[1];
    zdot[2] = r3 / kScale[2];
  }
  static std::array<double, 3> Unscale(const double* z) {
    return {z[0] * kScale[0], z[1] * kScale[1], z[2] * kScale[2]};
  }
};

SolverConfig Bdf(double rtol, double atol) {
  SolverConfig c;
  c.type = SolverConfig::Type::kCvode;
  c.method = SolverConfig::Method::kBdf;
  c.iteration = SolverConfig::Iteration::kNewton;
  c.rtol = rtol;
  c.atol = atol;
  c.max_num_steps = 100000;
  return c;
}

struct Reference {
  double t;
  std::array<double, 3> y;
};

// cvRoberts_dns.out (SUNDIALS), the rows at t = 0.4 * 10^k.
const Reference kCvRobertsDns[] = {
    {4.0e-01, {9.851641e-01, 3.386242e-05, 1.480205e-02}},
    {4.0e+00, {9.055097e-01, 2.240338e-05, 9.446793e-02}},
    {4.0e+01, {7.158017e-01, 9.185037e-06, 2.841892e-01}},
    {4.0e+02, {4.505360e-01, 3.223271e-06, 5.494608e-01}},
    {4.0e+03, {1.832066e-01, 8.942601e-07, 8.167925e-01}},
    {4.0e+04, {3.898824e-02, 1.621985e-07, 9.610116e-01}},
    {4.0e+05, {4.937043e-03, 1.984465e-08, 9.950629e-01}},
    {4.0e+06, {5.169987e-04, 2.069052e-09, 9.994830e-01}},
    {4.0e+07, {5.208146e-05, 2.083366e-10, 9.999479e-01}},
    {4.0e+08, {5.204550e-06, 2.081831e-11, 9.999948e-01}},
    {4.0e+09, {5.318402e-07, 2.127362e-12, 9.999995e-01}},
    {4.0e+10, {3.630684e-08, 1.452274e-13, 1.000000e+00}},
};

constexpr double kRtol = 1e-4;
constexpr std::array<double, 3> kAtol = {1e-8, 1e-14, 1e-6};

TEST(RobertsonTest, BdfMatchesCvRobertsDnsOutput) {
  ScaledRobertson system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(Bdf(kRtol, 1e-8), system);
  double z[3] = {1.0, 0.0, 0.0};
  solver->Reset(0.0, z);
  double worst_relative = 0.0;  // over y1 and y3 while they exceed 1e3 atol
  for (const Reference& ref : kCvRobertsDns) {
    solver->AdvanceTo(ref.t, z);
    const std::array<double, 3> y = ScaledRobertson::Unscale(z);
    for (int i = 0; i < 3; ++i) {
      // Both runs honour rtol 1e-4 and the example's atol; their global
      // errors are a small multiple of that, component by component. The
      // printed reference has 7 digits.
      const double tol = 10.0 * (kRtol * std::fabs(ref.y[i]) + kAtol[i]) +
                         5e-7 * std::fabs(ref.y[i]);
      EXPECT_NEAR(y[i], ref.y[i], tol) << "t = " << ref.t << ", y" << i + 1;
      if (std::fabs(ref.y[i]) > 1e3 * kAtol[i])
        worst_relative = std::max(worst_relative, std::fabs(y[i] / ref.y[i] - 1.0));
    }
    // Mass conservation: the three rates sum to zero, and BDF preserves
    // linear invariants up to the Newton and rounding error.
    EXPECT_NEAR(y[0] + y[1] + y[2], 1.0, 1e-6) << "t = " << ref.t;
  }
  RecordProperty("max_relative_deviation", std::to_string(worst_relative));
}

TEST(RobertsonTest, MassIsConservedThroughoutAndStaysNonNegative) {
  ScaledRobertson system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(Bdf(kRtol, 1e-8), system);
  double z[3] = {1.0, 0.0, 0.0};
  solver->Reset(0.0, z);
  // 40 output times per decade from 1e-6 to 4e10.
  for (int k = 0; k <= 40 * 16 + 26; ++k) {
    const double t = 1e-6 * std::pow(10.0, k / 40.0);
    if (t > 4e10) break;
    solver->AdvanceTo(t, z);
    const std::array<double, 3> y = ScaledRobertson::Unscale(z);
    ASSERT_NEAR(y[0] + y[1] + y[2], 1.0, 1e-6) << "t = " << t;
    ASSERT_GT(y[0], -kAtol[0]) << "t = " << t;
    ASSERT_GT(y[1], -kAtol[1]) << "t = " << t;
    ASSERT_GT(y[2], -kAtol[2]) << "t = " << t;
  }
}

TEST(RobertsonTest, TightBdfMatchesTheIvpTestSetReferenceAtOneE11) {
  // Test Set for IVP Solvers, ROBER, reference solution at t = 1e11.
  const std::array<double, 3> ref = {0.2083340149701255e-07, 0.8333360770334713e-13,
                                     0.9999999791665050};
  ScaledRobertson system;
  // atol 1e-14 scaled: (1e-14, 1e-20, 1e-12).
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(Bdf(1e-10, 1e-14), system);
  double z[3] = {1.0, 0.0, 0.0};
  solver->Reset(0.0, z);
  solver->AdvanceTo(1e11, z);
  const std::array<double, 3> y = ScaledRobertson::Unscale(z);
  EXPECT_NEAR(y[0], ref[0], 1e-4 * ref[0]);
  EXPECT_NEAR(y[1], ref[1], 1e-4 * ref[1]);
  EXPECT_NEAR(y[2], ref[2], 1e-9);
  EXPECT_NEAR(y[0] + y[1] + y[2], 1.0, 1e-9);
  RecordProperty("y1_relative_error", std::to_string(std::fabs(y[0] / ref[0] - 1.0)));
  RecordProperty("y2_relative_error", std::to_string(std::fabs(y[1] / ref[1] - 1.0)));
}

TEST(RobertsonTest, LateSolutionIsQuasiSteady) {
  // For t >> 1, y2 is in equilibrium with y1: 0.04 y1 = 1e4 y2 y3 + 3e7 y2^2
  // up to y2' (negligible), so y2 / y1 -> 0.04 / (1e4 y3) = 4e-6 as y3 -> 1.
  ScaledRobertson system;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(Bdf(1e-8, 1e-12), system);
  double z[3] = {1.0, 0.0, 0.0};
  solver->Reset(0.0, z);
  for (double t : {4e6, 4e7, 4e8}) {
    solver->AdvanceTo(t, z);
    const std::array<double, 3> y = ScaledRobertson::Unscale(z);
    const double balance = 0.04 * y[0] / (1e4 * y[1] * y[2] + 3e7 * y[1] * y[1]);
    EXPECT_NEAR(balance, 1.0, 1e-3) << "t = " << t;
  }
}

TEST(RobertsonTest, AutoSwitchesToBdfEarlyAndMatchesCvRobertsDnsOutput) {
  // ode45 alone would need some 10^4 steps per unit of time here (its
  // step is held at the stability limit of the fast reaction, about 1e-4
  // s) and 10^15 to reach 4e10; auto must see that in its first interval.
  ScaledRobertson system;
  SolverConfig config = Bdf(kRtol, 1e-8);
  config.type = SolverConfig::Type::kAuto;
  std::unique_ptr<ContinuousSolver> solver = MakeSolver(config, system);
  double z[3] = {1.0, 0.0, 0.0};
  solver->Reset(0.0, z);
  for (const Reference& ref : kCvRobertsDns) {
    solver->AdvanceTo(ref.t, z);
    const std::array<double, 3> y = ScaledRobertson::Unscale(z);
    for (int i = 0; i < 3; ++i) {
      const double tol = 10.0 * (kRtol * std::fabs(ref.y[i]) + kAtol[i]) +
                         5e-7 * std::fabs(ref.y[i]);
      EXPECT_NEAR(y[i], ref.y[i], tol) << "t = " << ref.t << ", y" << i + 1;
    }
    EXPECT_NEAR(y[0] + y[1] + y[2], 1.0, 1e-6) << "t = " << ref.t;
  }
  const std::string notes = solver->notes();
  RecordProperty("notes", notes);
  EXPECT_EQ(notes.rfind("auto: switched to ode15s at t = ", 0), 0u) << notes;
  EXPECT_NE(notes.find("the problem looks stiff"), std::string::npos) << notes;
  // The switch came within the first interval (t < 0.4) and the stats add
  // up: ode45's run and ode15s's, one restart each.
  const SolverStats s = solver->stats();
  EXPECT_EQ(s.restarts, 2);
  EXPECT_GT(s.jacobian_evaluations, 0);
  EXPECT_LT(s.steps, 5000);
  RecordProperty("steps", std::to_string(s.steps));
}

}  // namespace
}  // namespace blockflow
