#include "blockflow/blocks/continuous/transfer_function.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "block_test_util.h"
#include "blockflow/blocks/register.h"
#include "blockflow/engine/block_harness.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;
using Complex = std::complex<double>;

Complex Polyval(const std::vector<double>& p, Complex s) {
  Complex acc = 0.0;
  for (double c : p) acc = acc * s + c;
  return acc;
}

// C (sI - A)^-1 B + D of the block's realisation, which is read off the
// block itself: derivatives and output for unit states and a unit input.
Complex RealisedResponse(BlockHarness& h, Complex s) {
  const int n = h.block().num_continuous_states();
  Eigen::MatrixXcd a(n, n), b(n, 1), c(1, n);
  for (int j = 0; j < n; ++j) {
    std::vector<double> e(n, 0.0);
    e[j] = 1.0;
    h.SetContinuousState(e);
    h.SetInput("u", {0.0});
    const std::vector<double> column = h.Derivatives();
    for (int i = 0; i < n; ++i) a(i, j) = column[i];
    c(0, j) = h.Output("y")[0];
  }
  h.SetContinuousState(std::vector<double>(n, 0.0));
  h.SetInput("u", {1.0});
  const std::vector<double> column = h.Derivatives();
  for (int i = 0; i < n; ++i) b(i, 0) = column[i];
  const Complex d = h.Output("y")[0];
  if (n == 0) return d;
  const Eigen::MatrixXcd si = s * Eigen::MatrixXcd::Identity(n, n);
  return (c * (si - a).partialPivLu().solve(b))(0, 0) + d;
}

void ExpectRealises(const std::vector<double>& num, const std::vector<double>& den) {
  BlockHarness h(std::make_unique<TransferFunction>("tf", num, den));
  EXPECT_EQ(h.block().num_continuous_states(), static_cast<int>(den.size()) - 1);
  for (Complex s : {Complex(0.0, 0.5), Complex(2.0, 1.0), Complex(-0.3, 3.0), Complex(0.0, 0.0)}) {
    const Complex expected = Polyval(num, s) / Polyval(den, s);
    const Complex got = RealisedResponse(h, s);
    EXPECT_NEAR(got.real(), expected.real(), 1e-12 * (1 + std::abs(expected))) << s;
    EXPECT_NEAR(got.imag(), expected.imag(), 1e-12 * (1 + std::abs(expected))) << s;
  }
}

TEST(TransferFunctionTest, RealisationHasTheFrequencyResponseOfNumOverDen) {
  ExpectRealises({2.0, 1.0, -3.0, 4.0}, {2.0, 3.0, 5.0, 1.0});  // biproper, den[0] = 2
  ExpectRealises({1.0, 3.0}, {0.5, 1.5, 1.0});                  // strictly proper
  ExpectRealises({0.0, 0.0, 1.0, 2.0}, {1.0, 2.0, 3.0});        // leading zeros in num
  ExpectRealises({-1.5}, {1.0, 0.0, 0.0, 0.0, 1.0});            // fourth order
}

TEST(TransferFunctionTest, TransferFunctionFeedsThroughOnlyWhenNumAndDenHaveEqualDegree) {
  EXPECT_EQ(TransferFunction("tf", {1.0, 2.0}, {1.0, 3.0}).output(0).feedthrough,
            std::vector<int>{0});
  EXPECT_TRUE(TransferFunction("tf", {1.0}, {1.0, 3.0}).output(0).feedthrough.empty());
  EXPECT_TRUE(TransferFunction("tf", {0.0, 1.0}, {1.0, 3.0}).output(0).feedthrough.empty());
}

TEST(TransferFunctionTest, TransferFunctionOfDegreeZeroIsAGain) {
  BlockHarness h(std::make_unique<TransferFunction>("tf", std::vector<double>{3.0},
                                                    std::vector<double>{2.0}));
  EXPECT_EQ(h.block().num_continuous_states(), 0);
  h.SetInput("u", {4.0});
  EXPECT_EQ(h.Output("y")[0], 6.0);
}

TEST(TransferFunctionTest, TransferFunctionMatchesStepResponseOfFirstOrderLag) {
  auto log = Simulate(R"(
file_format: 1
t_end: 5
log_dt: 0.05
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  u:   {type: step, time: 0}
  lag: {type: transfer_function, num: [1], den: [1, 1]}
connections:
  - u.y -> lag.u
log: [lag.y]
)");
  const std::vector<double> y = Column(*log, "lag.y[0]");
  ASSERT_EQ(y.size(), 101u);
  for (size_t k = 0; k < y.size(); ++k) {
    const double t = log->times()[k];
    EXPECT_NEAR(y[k], 1.0 - std::exp(-t), 1e-8) << "t = " << t;
  }
}

TEST(TransferFunctionTest, TransferFunctionMatchesStepResponseOfUnderdampedSecondOrder) {
  // w^2 / (s^2 + 2 zeta w s + w^2), zeta = 0.5, w = 2, on two channels with
  // steps of 1 and -3.
  auto log = Simulate(R"(
file_format: 1
t_end: 6
log_dt: 0.05
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  u:  {type: step, time: 0, final: [1, -3]}
  tf: {type: transfer_function, num: [4], den: [1, 2, 4]}
connections:
  - u.y -> tf.u
log: [tf.y]
)");
  const double zeta = 0.5, w = 2.0, wd = w * std::sqrt(1 - zeta * zeta);
  for (size_t k = 0; k < log->num_rows(); ++k) {
    const double t = log->times()[k];
    const double unit = 1.0 - std::exp(-zeta * w * t) *
                                  (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) *
                                                          std::sin(wd * t));
    EXPECT_NEAR(log->value(k, 0), unit, 1e-7) << "t = " << t;
    EXPECT_NEAR(log->value(k, 1), -3.0 * unit, 3e-7) << "t = " << t;
  }
}

TEST(TransferFunctionTest, EveryChannelHasItsOwnStates) {
  BlockHarness h(std::make_unique<TransferFunction>("tf", std::vector<double>{1.0},
                                                    std::vector<double>{1.0, 3.0, 2.0}, 2));
  ASSERT_EQ(h.block().num_continuous_states(), 4);
  h.SetContinuousState({0.0, 0.0, 1.0, 0.5});
  h.SetInput("u", {0.0, 2.0});
  // Channel 0 is at rest; channel 1: x' = [x1, u - 2 x0 - 3 x1].
  EXPECT_EQ(h.Derivatives(), (std::vector<double>{0.0, 0.0, 0.5, 2.0 - 2.0 - 1.5}));
  EXPECT_EQ(h.Output("y"), (std::vector<double>{0.0, 1.0}));
}

// The coefficients are derived from num and den when a run starts: a den
// set into the context between two runs of one simulator gives the second
// run the new lag, 1 - exp(-t / tau) at t = 1 for tau = 0.5, then tau = 2.
TEST(TransferFunctionTest, ANewDenBetweenRunsIsTheNextRunsLag) {
  const LoadedDiagram d = LoadDiagramFromString(
      "file_format: 1\n"
      "t_end: 1\n"
      "solver: {type: cvode, rtol: 1e-10, atol: 1e-12}\n"
      "blocks:\n"
      "  one: {type: constant, value: 1}\n"
      "  lag: {type: transfer_function, num: [1], den: [0.5, 1]}\n"
      "connections: [one.y -> lag.u]\n"
      "log: [lag.y]\n",
      "lag.yaml", BuiltinBlockRegistry());
  Simulator sim(*d.diagram, d.options);
  const int lag = d.diagram->FindBlock("lag");
  const int den = d.diagram->block(lag).FindParameter("den");
  for (double tau : {0.5, 2.0}) {
    const std::vector<double> value = {tau, 1.0};
    sim.context().SetParameter(lag, den, value);
    MemorySink sink;
    sim.SetLog(d.log_signals, &sink);
    sim.Run();
    EXPECT_NEAR(sink.value(sink.num_rows() - 1, 0), 1.0 - std::exp(-1.0 / tau), 1e-8) << tau;
  }
}

TEST(TransferFunctionTest, TransferFunctionRejectsImproperOrZeroLeadingDenominator) {
  EXPECT_THROW(TransferFunction("tf", {1.0, 0.0, 0.0}, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(TransferFunction("tf", {1.0}, {0.0, 1.0}), std::invalid_argument);
  const char* kDiagram = R"(
file_format: 1
blocks:
  u:  {type: constant, value: 1}
  tf: {type: transfer_function,
       num: %s,
       den: %s}
connections:
  - u.y -> tf.u
)";
  char text[256];
  std::snprintf(text, sizeof text, kDiagram, "[1, 0, 0]", "[1, 1]");
  const InputError improper_error = LoadError(text);
  const Diagnostic* improper = FindDiagnostic(improper_error, ErrorKind::kOutOfRange);
  ASSERT_TRUE(improper);
  EXPECT_EQ(improper->loc.line, 6);
  std::snprintf(text, sizeof text, kDiagram, "[1]", "[0, 1]");
  const InputError zero_error = LoadError(text);
  const Diagnostic* zero = FindDiagnostic(zero_error, ErrorKind::kOutOfRange);
  ASSERT_TRUE(zero);
  EXPECT_EQ(zero->loc.line, 7);
}

}  // namespace
}  // namespace blockflow
