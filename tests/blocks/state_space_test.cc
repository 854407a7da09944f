#include "blockflow/blocks/continuous/state_space.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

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

// A damped oscillator with two inputs and three outputs.
struct Plant {
  Eigen::MatrixXd a{{0.0, 1.0}, {-4.0, -0.8}};
  Eigen::MatrixXd b{{0.0, 1.0}, {2.0, 0.0}};
  Eigen::MatrixXd c{{1.0, 0.0}, {0.5, 1.0}, {1.0, 1.0}};
  Eigen::MatrixXd d{{0.0, 0.0}, {0.0, 0.3}, {0.0, 0.0}};
};

std::vector<double> ToStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

TEST(StateSpaceTest, StateSpaceDerivativesAreAxPlusBu) {
  Plant p;
  BlockHarness h(std::make_unique<StateSpace>("ss", p.a, p.b, p.c, p.d));
  EXPECT_EQ(h.block().input(0).width, 2);
  EXPECT_EQ(h.block().output(0).width, 3);
  EXPECT_EQ(h.block().num_continuous_states(), 2);
  const Eigen::Vector2d x(0.7, -1.2), u(1.5, -2.0);
  h.SetContinuousState(ToStd(x));
  h.SetInput("u", ToStd(u));
  const std::vector<double> xdot = h.Derivatives();
  const Eigen::VectorXd expected = p.a * x + p.b * u;
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(xdot[i], expected[i], 1e-15);
  const std::vector<double> y = h.Output("y");
  const Eigen::VectorXd y_expected = p.c * x + p.d * u;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i], y_expected[i], 1e-15);
}

TEST(StateSpaceTest, StateSpaceStartsAtItsInitialState) {
  Plant p;
  BlockHarness h(std::make_unique<StateSpace>("ss", p.a, p.b, p.c, p.d,
                                              std::vector<double>{0.25, -4.0}));
  EXPECT_EQ(h.ContinuousState(), (std::vector<double>{0.25, -4.0}));
  BlockHarness broadcast(std::make_unique<StateSpace>("ss", p.a, p.b, p.c, p.d,
                                                      std::vector<double>{3.0}));
  EXPECT_EQ(broadcast.ContinuousState(), (std::vector<double>{3.0, 3.0}));
}

TEST(StateSpaceTest, StateSpaceFeedsThroughOnlyWhenDHasANonzeroEntry) {
  Plant p;
  StateSpace proper("ss", p.a, p.b, p.c, p.d);
  EXPECT_EQ(proper.output(0).feedthrough, std::vector<int>{0});
  StateSpace strictly("ss", p.a, p.b, p.c, Eigen::MatrixXd::Zero(3, 2));
  EXPECT_TRUE(strictly.output(0).feedthrough.empty());
  StateSpace absent("ss", p.a, p.b, p.c);
  EXPECT_TRUE(absent.output(0).feedthrough.empty());
  EXPECT_LT(absent.FindParameter("D"), 0);
}

TEST(StateSpaceTest, StateSpaceMatchesTheMatrixExponentialSolution) {
  // With u constant, x(t) = e^{At} x0 + int_0^t e^{As} ds B u: both are
  // blocks of exp(M t), M = [[A, B u], [0, 0]].
  auto log = Simulate(R"(
file_format: 1
t_end: 5
log_dt: 0.1
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  u:  {type: constant, value: [1.5, -1]}
  ss: {type: state_space, A: [[0, 1], [-4, -0.8]], B: [[0, 1], [2, 0]],
       C: [[1, 0], [0.5, 1], [1, 1]], D: [[0, 0], [0, 0.3], [0, 0]], initial: [1, -0.5]}
connections:
  - u.y -> ss.u
log: [ss.y]
)");
  Plant p;
  const Eigen::Vector2d x0(1.0, -0.5), u(1.5, -1.0);
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m.topLeftCorner(2, 2) = p.a;
  m.topRightCorner(2, 1) = p.b * u;
  ASSERT_EQ(log->num_rows(), 51u);
  for (size_t k = 0; k < log->num_rows(); ++k) {
    const double t = log->times()[k];
    const Eigen::Matrix3d e = (m * t).exp();
    const Eigen::Vector2d x = e.topLeftCorner(2, 2) * x0 + e.topRightCorner(2, 1);
    const Eigen::VectorXd y = p.c * x + p.d * u;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(log->value(k, i), y[i], 1e-7) << "t = " << t;
  }
}

TEST(StateSpaceTest, StrictlyProperStateSpaceBreaksAnAlgebraicLoop) {
  const char* kLoop = R"(
file_format: 1
blocks:
  k:  {type: gain, k: -2}
  ss: {type: state_space, A: -1, B: 1, C: 1%s}
connections:
  - ss.y -> k.u
  - k.y -> ss.u
)";
  char text[512];
  std::snprintf(text, sizeof text, kLoop, "");
  EXPECT_NO_THROW(Load(text));
  std::snprintf(text, sizeof text, kLoop, ", D: 0.5");
  FindDiagnostic(LoadError(text), ErrorKind::kAlgebraicLoop);
}

TEST(StateSpaceTest, StateSpaceRejectsInconsistentDimensionsAtTheOffendingMatrix) {
  const char* kDiagram = R"(
file_format: 1
blocks:
  u:  {type: constant, value: 1}
  ss: {type: state_space,
       A: %s,
       B: %s,
       C: %s,
       D: %s,
       initial: %s}
connections:
  - u.y -> ss.u
)";
  struct Case {
    const char *a, *b, *c, *d, *initial;
    int line;  // of the offending parameter
  };
  const Case cases[] = {
      {"[[1, 2]]", "[[1]]", "[[1]]", "0", "0", 6},                      // A not square
      {"[[0, 1], [-1, 0]]", "[0, 1]", "[[1, 0]]", "0", "0", 7},         // B a row
      {"[[0, 1], [-1, 0]]", "[[0], [1]]", "[[1, 0, 0]]", "0", "0", 8},  // C too wide
      {"[[0, 1], [-1, 0]]", "[[0], [1]]", "[[1, 0]]", "[1, 2]", "0", 9},
      {"[[0, 1], [-1, 0]]", "[[0], [1]]", "[[1, 0]]", "0", "[1, 2, 3]", 10},
  };
  for (const Case& c : cases) {
    char text[512];
    std::snprintf(text, sizeof text, kDiagram, c.a, c.b, c.c, c.d, c.initial);
    InputError e = LoadError(text);
    const Diagnostic* d = FindDiagnostic(e, ErrorKind::kWidthMismatch);
    ASSERT_TRUE(d) << text;
    EXPECT_EQ(d->loc.line, c.line) << d->message;
  }
  Plant p;
  EXPECT_THROW(StateSpace("ss", p.a, p.b, p.c.leftCols(1)), std::invalid_argument);
}

TEST(StateSpaceTest, StateSpaceMatricesAreRowMajorParametersThatARunMayOverride) {
  Plant p;
  BlockHarness h(std::make_unique<StateSpace>("ss", p.a, p.b, p.c, p.d));
  const int a = h.block().FindParameter("A");
  ASSERT_GE(a, 0);
  EXPECT_EQ(h.block().parameter(a).value, (std::vector<double>{0.0, 1.0, -4.0, -0.8}));
  const std::vector<double> a_new{-1.0, 0.0, 0.0, -3.0};
  h.context().SetParameter(h.context().diagram().FindBlock("ss"), a, a_new);
  h.SetContinuousState({2.0, 1.0});
  h.SetInput("u", {0.0, 0.0});
  EXPECT_EQ(h.Derivatives(), (std::vector<double>{-2.0, -3.0}));
}

}  // namespace
}  // namespace blockflow
