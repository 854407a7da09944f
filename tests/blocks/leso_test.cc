#include "blockflow/blocks/quadrotor/leso.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::Load;
using testing::LoadError;
using testing::Simulate;

constexpr double kB = 1.0 / 0.094;  // nominal input gain 1/Ixx
constexpr double kTs = 0.02;

std::unique_ptr<Leso> ContinuousLeso(std::vector<double> omega_o, std::vector<double> b,
                                     int width) {
  return std::make_unique<Leso>("obs", std::move(omega_o), std::move(b),
                                std::vector<double>{0.0}, width);
}

std::unique_ptr<Leso> DiscreteLeso(double omega_o, double b, double period = kTs) {
  return std::make_unique<Leso>("obs", std::vector<double>{omega_o}, std::vector<double>{b},
                                std::vector<double>{0.0}, 1, SampleTime::Discrete(period));
}

// The Jacobian of the continuous observer's derivatives with respect to
// its state z, by central differences around a nonzero point (exact up to
// rounding, since the observer is linear in z).
Eigen::MatrixXd StateJacobian(BlockHarness& h) {
  const int n = h.block().num_continuous_states();
  std::vector<double> z0(n);
  for (int j = 0; j < n; ++j) z0[j] = 0.1 * (j + 1) - 0.25;
  Eigen::MatrixXd jac(n, n);
  const double step = 1.0;  // linear: any step is exact but for rounding
  for (int j = 0; j < n; ++j) {
    std::vector<double> z = z0;
    z[j] = z0[j] + step;
    h.SetContinuousState(z);
    const std::vector<double> up = h.Derivatives();
    z[j] = z0[j] - step;
    h.SetContinuousState(z);
    const std::vector<double> down = h.Derivatives();
    for (int i = 0; i < n; ++i) jac(i, j) = (up[i] - down[i]) / (2.0 * step);
  }
  return jac;
}

// The error matrix of the discrete observer for one channel: with y = 0
// and u[k-1] = 0, z[k] = (I - Lc C) Phi z[k-1], so column j is the output
// for z[k-1] = e_j.
Eigen::Matrix3d DiscreteErrorMatrix(BlockHarness& h) {
  h.SetInput("y", {0.0});
  h.SetInput("u", {0.0});
  Eigen::Matrix3d m;
  for (int j = 0; j < 3; ++j) {
    std::vector<double> xd(4, 0.0);
    xd[j] = 1.0;
    h.SetDiscreteState(xd);
    const std::vector<double> z = h.Output("z");
    for (int i = 0; i < 3; ++i) m(i, j) = z[i];
  }
  return m;
}

// [c2, c1, c0] of det(s I - m) = s^3 + c2 s^2 + c1 s + c0.
Eigen::Vector3d CharacteristicPolynomial(const Eigen::Matrix3d& m) {
  const double trace = m.trace();
  return {-trace, 0.5 * (trace * trace - (m * m).trace()), -m.determinant()};
}

void ExpectPolynomialNear(const Eigen::Vector3d& got, const Eigen::Vector3d& want,
                          double relative) {
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(got[i], want[i], relative * std::max(1.0, std::fabs(want[i])))
        << "coefficient of s^" << (2 - i);
}

// (s - pole)^3 as [c2, c1, c0]: (s + omega_o)^3 for pole = -omega_o, (s - beta)^3.
Eigen::Vector3d TriplePoleAt(double pole) {
  return {-3.0 * pole, 3.0 * pole * pole, -pole * pole * pole};
}

// The current estimator of docs/paper_blocks.md#leso, written out independently of the
// block.
struct HandEstimator {
  HandEstimator(double omega_o, double b, double t) : b(b), t(t) {
    const double beta = std::exp(-omega_o * t);
    lc[0] = 1 - beta * beta * beta;
    lc[1] = 3 * (1 - beta) * (1 - beta) * (1 + beta) / (2 * t);
    lc[2] = std::pow(1 - beta, 3) / (t * t);
  }
  void Step(const double* z_prev, double u_prev, double y, double* z) const {
    const double zbar[3] = {
        z_prev[0] + t * z_prev[1] + t * t / 2 * z_prev[2] + b * t * t / 2 * u_prev,
        z_prev[1] + t * z_prev[2] + b * t * u_prev, z_prev[2]};
    for (int i = 0; i < 3; ++i) z[i] = zbar[i] + lc[i] * (y - zbar[0]);
  }
  double b, t, lc[3];
};

int BlockIndex(BlockHarness& h) { return h.context().diagram().FindBlock("obs"); }

void Override(BlockHarness& h, const std::string& param, std::vector<double> value) {
  h.context().SetParameter(BlockIndex(h), h.block().FindParameter(param), value);
}

// ---------------------------------------------------------------------------
// Continuous mode.

TEST(LesoTest, ObserverErrorPolesAreAtMinusOmega) {
  // Two channels with different bandwidths: the Jacobian (A - L C per
  // channel) is block diagonal in the channel-major layout, and each block
  // has the characteristic polynomial (s + omega_o)^3.
  BlockHarness h(ContinuousLeso({40.0, 25.0}, {kB, 2.0}, 2));
  h.SetInput("y", {0.3, -0.1});
  h.SetInput("u", {0.7, 1.1});
  const Eigen::MatrixXd jac = StateJacobian(h);
  EXPECT_EQ(jac.topRightCorner(3, 3).norm(), 0.0);
  EXPECT_EQ(jac.bottomLeftCorner(3, 3).norm(), 0.0);
  ExpectPolynomialNear(CharacteristicPolynomial(jac.topLeftCorner(3, 3)), TriplePoleAt(-40.0),
                       1e-12);
  ExpectPolynomialNear(CharacteristicPolynomial(jac.bottomRightCorner(3, 3)),
                       TriplePoleAt(-25.0), 1e-12);
}

TEST(LesoTest, ContinuousDerivativesAreTheObserverEquations) {
  const double w = 40.0;
  BlockHarness h(ContinuousLeso({w}, {kB}, 1));
  h.SetContinuousState({0.2, -1.0, 3.0});
  h.SetInput("y", {0.25});
  h.SetInput("u", {0.5});
  const std::vector<double> zdot = h.Derivatives();
  const double e = 0.25 - 0.2;
  EXPECT_NEAR(zdot[0], -1.0 + 3 * w * e, 1e-12);
  EXPECT_NEAR(zdot[1], 3.0 + 3 * w * w * e + kB * 0.5, 1e-10);
  EXPECT_NEAR(zdot[2], w * w * w * e, 1e-9);
  EXPECT_EQ(h.Output("z"), (std::vector<double>{0.2, -1.0, 3.0}));
}

TEST(LesoTest, ContinuousLesoHasNoDirectFeedthrough) {
  Leso leso("obs", {40.0}, {kB}, {0.0}, 3);
  EXPECT_FALSE(leso.is_discrete());
  EXPECT_TRUE(leso.sample_time().is_continuous());
  EXPECT_TRUE(leso.output(0).feedthrough.empty());
  EXPECT_EQ(leso.output(0).width, 9);
  EXPECT_EQ(leso.num_continuous_states(), 9);
  EXPECT_EQ(leso.num_discrete_states(), 0);
}

TEST(LesoTest, LesoStartsAtItsInitialEstimate) {
  BlockHarness h(std::make_unique<Leso>("obs", std::vector<double>{40.0},
                                        std::vector<double>{kB},
                                        std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, 2));
  EXPECT_EQ(h.ContinuousState(), (std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6}));
  BlockHarness d(std::make_unique<Leso>("obs", std::vector<double>{40.0},
                                        std::vector<double>{kB},
                                        std::vector<double>{0.1, 0.2, 0.3}, 1,
                                        SampleTime::Discrete(kTs)));
  EXPECT_EQ(d.DiscreteState(), (std::vector<double>{0.1, 0.2, 0.3, 0.0}));  // u[-1] = 0
}

TEST(LesoTest, ContinuousLesoReadsOmegaAndBFromTheContext) {
  BlockHarness h(ContinuousLeso({40.0}, {kB}, 1));
  Override(h, "omega_o", {10.0});
  ExpectPolynomialNear(CharacteristicPolynomial(StateJacobian(h)), TriplePoleAt(-10.0), 1e-12);
  // b: the sensitivity of z2' to u.
  Override(h, "b", {3.0});
  h.SetContinuousState({0.0, 0.0, 0.0});
  h.SetInput("y", {0.0});
  h.SetInput("u", {2.0});
  EXPECT_NEAR(h.Derivatives()[1], 6.0, 1e-15);
}

// The double integrator x'' = b u + f with a constant f = 2.5, x(0) = 0.3,
// x'(0) = -0.2, driven by u = 0.5 sin(2 pi 1.3 t) (held by a zoh at Ts
// when `zoh`), with `observer` (a YAML map) fed y = x and the same u.
std::string PlantDiagram(const std::string& observer, bool zoh) {
  std::string yaml = R"(
file_format: 1
t_end: 1.5
log_dt: 0.02
solver: {type: cvode, rtol: 1e-11, atol: 1e-13}
blocks:
  u:     {type: sine, amplitude: 0.5, frequency: 1.3}
  gain:  {type: gain, k: "= 1/0.094"}
  f:     {type: constant, value: 2.5}
  accel: {type: sum, signs: "++"}
  rate:  {type: integrator, initial: -0.2}
  angle: {type: integrator, initial: 0.3}
  obs:   )" + observer + "\n";
  if (zoh) yaml += "  hold:  {type: zoh, sample_time: 0.02}\n";
  yaml += R"(connections:
  - gain.y -> accel.u0
  - f.y -> accel.u1
  - accel.y -> rate.u
  - rate.y -> angle.u
  - angle.y -> obs.y
)";
  yaml += zoh ? "  - u.y -> hold.u\n  - hold.y -> gain.u\n  - hold.y -> obs.u\n"
              : "  - u.y -> gain.u\n  - u.y -> obs.u\n";
  return yaml + "log: [angle.y, rate.y, obs.z]\n";
}

struct Errors {
  double angle = 0, rate = 0, disturbance = 0;
  double initial_disturbance = 0;  // |z3 - f| at t = 0
};

// The largest estimation errors over t >= t0.
Errors EstimationErrors(const MemorySink& log, double t0) {
  const std::vector<double> x = Column(log, "angle.y[0]"), v = Column(log, "rate.y[0]");
  const std::vector<double> z1 = Column(log, "obs.z[0]"), z2 = Column(log, "obs.z[1]"),
                            z3 = Column(log, "obs.z[2]");
  Errors e;
  e.initial_disturbance = std::fabs(z3[0] - 2.5);
  for (size_t k = 0; k < x.size(); ++k) {
    if (log.times()[k] < t0) continue;
    e.angle = std::max(e.angle, std::fabs(z1[k] - x[k]));
    e.rate = std::max(e.rate, std::fabs(z2[k] - v[k]));
    e.disturbance = std::max(e.disturbance, std::fabs(z3[k] - 2.5));
  }
  return e;
}

TEST(LesoTest, ContinuousLesoConvergesToStateAndConstantDisturbance) {
  auto log = Simulate(PlantDiagram("{type: leso, omega_o: 40, b: \"= 1/0.094\"}", false));
  // The error obeys e' = (A - L C) e, with every pole at -40: after 40 time
  // constants only the solver's error is left (measured: about 1e-15, 1e-13
  // and 2e-12).
  const Errors e = EstimationErrors(*log, 1.0);
  EXPECT_GT(e.initial_disturbance, 2.0);
  EXPECT_LT(e.angle, 1e-10);
  EXPECT_LT(e.rate, 1e-9);
  EXPECT_LT(e.disturbance, 1e-8);
}

// ---------------------------------------------------------------------------
// Discrete mode.

TEST(LesoTest, DiscreteObserverErrorPolesAreAtExpMinusOmegaTs) {
  for (double w : {40.0, 10.0, 150.0}) {
    SCOPED_TRACE(w);
    BlockHarness h(DiscreteLeso(w, kB));
    ExpectPolynomialNear(CharacteristicPolynomial(DiscreteErrorMatrix(h)),
                         TriplePoleAt(std::exp(-w * kTs)), 1e-12);
  }
}

TEST(LesoTest, DiscreteLesoReadsOmegaFromTheContext) {
  BlockHarness h(DiscreteLeso(40.0, kB));
  Override(h, "omega_o", {20.0});
  ExpectPolynomialNear(CharacteristicPolynomial(DiscreteErrorMatrix(h)),
                       TriplePoleAt(std::exp(-20.0 * kTs)), 1e-12);
}

TEST(LesoTest, DiscreteOutputUsesTheSampleOfThisHitAndTheInputOfTheLastInterval) {
  const double w = 40.0, t = kTs, b = kB;
  BlockHarness h(DiscreteLeso(w, b));
  const double z_prev[3] = {0.2, -0.4, 1.5}, u_prev = 0.3, y = 0.27;
  h.SetDiscreteState({z_prev[0], z_prev[1], z_prev[2], u_prev});
  h.SetInput("y", {y});
  h.SetInput("u", {-5.0});
  const HandEstimator hand(w, b, t);
  double z_expected[3];
  hand.Step(z_prev, u_prev, y, z_expected);
  const std::vector<double> z = h.Output("z");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(z[i], z_expected[i], 1e-12) << i;
  // The current u does not reach the output of this hit ...
  h.SetInput("u", {7.0});
  EXPECT_EQ(h.Output("z"), z);
  // ... the sample of this hit does, through Lc.
  h.SetInput("y", {y + 1e-3});
  const std::vector<double> z_moved = h.Output("z");
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR((z_moved[i] - z[i]) / 1e-3, hand.lc[i], 1e-6 * hand.lc[i]) << i;
  // The update stores z[k] and the u applied from this hit on.
  const std::vector<double> next = h.DiscreteUpdate();
  ASSERT_EQ(next.size(), 4u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(next[i], z_moved[i]);
  EXPECT_EQ(next[3], 7.0);
}

TEST(LesoTest, DiscreteLesoFeedsThroughFromYOnly) {
  Leso leso("obs", {40.0}, {kB}, {0.0}, 3, SampleTime::Discrete(kTs));
  EXPECT_TRUE(leso.is_discrete());
  EXPECT_EQ(leso.sample_time(), SampleTime::Discrete(kTs));
  EXPECT_EQ(leso.output(0).feedthrough, std::vector<int>{leso.FindInput("y")});
  EXPECT_EQ(leso.num_continuous_states(), 0);
  EXPECT_EQ(leso.num_discrete_states(), 12);  // z and u of the last hit
}

TEST(LesoTest, DiscreteLesoMatchesHandIterationOfTheCurrentEstimator) {
  // y sampled from a sine, u a step at t = 0.11 (between hits 5 and 6), so
  // z[6] must not see the step and z[7] must.
  auto log = Simulate(R"(
file_format: 1
t_end: 0.5
blocks:
  y:   {type: sine, amplitude: 0.4, frequency: 2, bias: 0.1}
  u:   {type: step, time: 0.11, initial: 0.5, final: -1.5}
  obs: {type: leso, mode: discrete, sample_time: 0.02, omega_o: 40, b: 8, initial: [0.1, -0.2, 0.3]}
connections:
  - y.y -> obs.y
  - u.y -> obs.u
log: [obs.z]
)");
  const double t = 0.02;
  const HandEstimator hand(/* omega_o = */ 40.0, /* b = */ 8.0, t);
  double z[3] = {0.1, -0.2, 0.3}, u_prev = 0.0;
  int hits = 0;
  for (size_t row = 0; row < log->num_rows(); ++row) {
    const double time = log->times()[row];
    const long k = std::lround(time / t);
    if (std::fabs(time - k * t) > 1e-12) continue;  // not a hit
    const double y = 0.1 + 0.4 * std::sin(2 * std::numbers::pi * 2 * time);
    const double z_prev[3] = {z[0], z[1], z[2]};
    hand.Step(z_prev, u_prev, y, z);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(log->value(row, i), z[i], 1e-12 * (1 + std::fabs(z[i])))
          << "hit " << k << " z" << i + 1;
    u_prev = time >= 0.11 ? -1.5 : 0.5;
    ++hits;
  }
  EXPECT_EQ(hits, 26);
}

TEST(LesoTest, DiscreteLesoConvergesOnTheZohDoubleIntegrator) {
  // The ZOH model is exact for a held u and a constant f, so the estimate
  // converges to the true state and disturbance at the hits.
  auto log = Simulate(PlantDiagram(
      "{type: leso, mode: discrete, sample_time: 0.02, omega_o: 40, b: \"= 1/0.094\"}", true));
  const Errors e = EstimationErrors(*log, 1.0);
  // What is left is the solver's error in x at the hits (it scales with
  // rtol), amplified by Lc: about 2e-11, 5e-9 and 8e-8 at rtol = 1e-11.
  EXPECT_GT(e.initial_disturbance, 2.0);
  EXPECT_LT(e.angle, 1e-9);
  EXPECT_LT(e.rate, 1e-7);
  EXPECT_LT(e.disturbance, 1e-6);
}

TEST(LesoTest, DiscreteLesoSamplesAtTwentyMillisecondsByDefault) {
  LoadedDiagram d = Load(R"(
file_format: 1
blocks:
  y:   {type: constant, value: 1}
  obs: {type: leso, mode: discrete, omega_o: 40, b: 10}
connections:
  - y.y -> obs.y
  - y.y -> obs.u
)");
  EXPECT_EQ(d.diagram->block(d.diagram->FindBlock("obs")).sample_time(),
            SampleTime::Discrete(0.02));
}

// ---------------------------------------------------------------------------
// In a loop, and bad parameters.

// The canonical diagram's loop: the estimate drives a law (direct
// feedthrough) whose output is the observer's input `wire_into` ("u", as in
// docs/paper_blocks.md#figure-3, or "y"); the other input is a constant.
std::string LoopDiagram(const std::string& mode, const std::string& wire_into) {
  return R"(
file_format: 1
t_end: 0.1
blocks:
  ref: {type: constant, value: 1}
  obs: {type: leso, omega_o: 40, b: 10, )" + mode + R"(}
  pick: {type: selector, indices: [2]}
  law: {type: gain, k: -0.1}
connections:
  - ref.y -> obs.)" + (wire_into == "u" ? "y" : "u") + R"(
  - obs.z -> pick.u
  - pick.y -> law.u
  - law.y -> obs.)" + wire_into + "\n";
}

TEST(LesoTest, LoopThroughTheObserverInputUIsNotAnAlgebraicLoop) {
  for (const char* mode : {"mode: continuous", "mode: discrete, sample_time: 0.02"}) {
    SCOPED_TRACE(mode);
    EXPECT_NO_THROW(Simulate(LoopDiagram(mode, "u")));
  }
}

TEST(LesoTest, DiscreteLesoLoopThroughTheMeasurementIsAnAlgebraicLoop) {
  EXPECT_NO_THROW(Simulate(LoopDiagram("mode: continuous", "y")));
  FindDiagnostic(LoadError(LoopDiagram("mode: discrete, sample_time: 0.02", "y")),
                 ErrorKind::kAlgebraicLoop);
}

TEST(LesoTest, LesoRejectsBadParameters) {
  const char* kDiagram = R"(
file_format: 1
blocks:
  y:   {type: constant, value: 1}
  obs: {type: leso, %s}
connections:
  - y.y -> obs.y
  - y.y -> obs.u
)";
  auto error_of = [&](const char* params) {
    char text[512];
    std::snprintf(text, sizeof text, kDiagram, params);
    return LoadError(text);
  };
  FindDiagnostic(error_of("omega_o: 40"), ErrorKind::kMissingParameter);  // no b
  FindDiagnostic(error_of("b: 10"), ErrorKind::kMissingParameter);        // no omega_o
  FindDiagnostic(error_of("omega_o: 0, b: 10"), ErrorKind::kOutOfRange);
  FindDiagnostic(error_of("omega_o: 40, b: 10, mode: discreet"), ErrorKind::kBadValue);
  FindDiagnostic(error_of("omega_o: 40, b: 10, sample_time: 0.02"), ErrorKind::kSampleTime);
  FindDiagnostic(error_of("omega_o: 40, b: 10, mode: discrete, sample_time: inherited"),
                 ErrorKind::kSampleTime);
  const InputError e = error_of("width: 2, omega_o: 40, b: 10, initial: [1, 2]");
  const Diagnostic* d = FindDiagnostic(e, ErrorKind::kWidthMismatch);
  ASSERT_TRUE(d);
  EXPECT_NE(d->message.find("3*width = 6"), std::string::npos) << d->message;
}

TEST(LesoTest, LesoConstructorRejectsWhatTheLoaderWould) {
  EXPECT_THROW(Leso("obs", {0.0}, {1.0}, {0.0}, 1), std::invalid_argument);
  EXPECT_THROW(Leso("obs", {40.0, 40.0, 40.0}, {1.0}, {0.0}, 2), std::invalid_argument);
  EXPECT_THROW(Leso("obs", {40.0}, {1.0}, {0.0, 0.0}, 1), std::invalid_argument);
  EXPECT_THROW(Leso("obs", {40.0}, {1.0}, {0.0}, 1, SampleTime::Inherited()),
               std::invalid_argument);
}

}  // namespace
}  // namespace blockflow
