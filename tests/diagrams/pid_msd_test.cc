// diagrams/examples/pid_msd.yaml: a mass-spring-damper under the pid
// block. In the linear case the run is the closed loop's step response,
// computed here independently from the closed loop's matrices with Eigen's
// matrix exponential; with the force limited (pid_msd_saturated.yaml),
// anti-windup must cut the overshoot the wound-up integrator causes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "blockflow/blocks/testing.h"

namespace blockflow {
namespace {

const std::string kExamples = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/examples/";

// The diagram's values (pid_msd.yaml).
constexpr double kM = 1.0, kC = 2.0, kK = 5.0;
constexpr double kP = 20.0, kI = 30.0, kD = 5.0, kN = 50.0;

// The closed loop X = [x, x', xi, xf] under r = 1, with e_p = e_i = r - x,
// e_d = -x (c = 0): d = N (D e_d - xf), u = P e_p + xi + d,
//   x'' = (u - c x' - k x) / m,  xi' = I e_i,  xf' = d,
// from rest: X(t) = A^-1 (e^{At} - 1) B.
Eigen::Vector4d ClosedLoopState(double t) {
  Eigen::Matrix4d a;
  a << 0, 1, 0, 0,                                         //
      (-kP - kN * kD - kK) / kM, -kC / kM, 1 / kM, -kN / kM,  //
      -kI, 0, 0, 0,                                         //
      -kN * kD, 0, 0, -kN;
  const Eigen::Vector4d b(0, kP / kM, kI, 0);
  const Eigen::Matrix4d e = (a * t).exp();
  return a.partialPivLu().solve((e - Eigen::Matrix4d::Identity()) * b);
}

TEST(PidMsdTest, TheLinearLoopFollowsTheClosedLoopStepResponse) {
  DiagramRun run = BuiltinDiagramRun(kExamples + "pid_msd.yaml");
  run.Run();
  const std::vector<double> x = run.Signal("position.y");
  const std::vector<double> u = run.Signal("pid.u");
  ASSERT_GT(x.size(), 400u);
  double worst_x = 0.0, worst_u = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    const double t = run.times()[k];
    const Eigen::Vector4d s = ClosedLoopState(t);
    const double u_exact = kP * (1.0 - s[0]) + s[2] + kN * (kD * -s[0] - s[3]);
    worst_x = std::max(worst_x, std::fabs(x[k] - s[0]));
    worst_u = std::max(worst_u, std::fabs(u[k] - u_exact));
  }
  EXPECT_LT(worst_x, 1e-6);
  EXPECT_LT(worst_u, 1e-6);
  EXPECT_NEAR(x.back(), 1.0, 1e-3);  // the integrator removes the offset
}

double Overshoot(const std::string& anti_windup) {
  LoadOptions o;
  o.sets = {"pid.anti_windup=" + anti_windup};
  DiagramRun run = BuiltinDiagramRun(kExamples + "pid_msd_saturated.yaml", o);
  run.Run();
  const std::vector<double> x = run.Signal("position.y");
  const std::vector<double> u = run.Signal("pid.u");
  EXPECT_LE(*std::max_element(u.begin(), u.end()), 8.0);
  EXPECT_GE(*std::min_element(u.begin(), u.end()), -8.0);
  EXPECT_NEAR(x.back(), 1.0, 1e-2) << anti_windup;
  return *std::max_element(x.begin(), x.end()) - 1.0;
}

TEST(PidMsdTest, AntiWindupCutsTheOvershootOfTheSaturatedLoop) {
  const double none = Overshoot("none");
  const double clamping = Overshoot("clamping");
  const double back_calculation = Overshoot("back_calculation");
  // The linear loop's overshoot, from the closed form's peak.
  double linear = 0.0;
  for (double t = 0.0; t <= 5.0; t += 1e-3) linear = std::max(linear, ClosedLoopState(t)[0] - 1.0);
  // Wound up during the rise, the integrator adds to the linear loop's
  // overshoot; either anti-windup cuts it to less than half.
  EXPECT_GT(none, linear + 0.05);
  EXPECT_LT(clamping, 0.5 * none);
  EXPECT_LT(back_calculation, 0.5 * none);
}

}  // namespace
}  // namespace blockflow
