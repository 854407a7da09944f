#include "blockflow/blocks/discrete/discrete_state_space.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;

std::vector<double> ToStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

TEST(DiscreteStateSpaceTest, DiscreteStateSpaceUpdateIsAxPlusBuAndOutputIsCxPlusDu) {
  const Eigen::MatrixXd a{{0.9, 0.2}, {-0.1, 0.7}}, b{{1.0}, {0.5}}, c{{1.0, -1.0}}, d{{2.0}};
  BlockHarness h(std::make_unique<DiscreteStateSpace>("dss", a, b, c, d,
                                                      std::vector<double>{1.0, 2.0},
                                                      SampleTime::Discrete(0.1)));
  EXPECT_EQ(h.DiscreteState(), (std::vector<double>{1.0, 2.0}));
  const Eigen::Vector2d x(0.3, -0.6);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 4.0);
  h.SetDiscreteState(ToStd(x));
  h.SetInput("u", ToStd(u));
  const std::vector<double> next = h.DiscreteUpdate();
  const Eigen::VectorXd next_expected = a * x + b * u;
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(next[i], next_expected[i], 1e-15);
  EXPECT_NEAR(h.Output("y")[0], (c * x + d * u)[0], 1e-15);
}

TEST(DiscreteStateSpaceTest, DiscreteStateSpaceFeedsThroughOnlyWhenDIsNonzero) {
  const Eigen::MatrixXd a{{0.5}}, b{{1.0}}, c{{1.0}};
  const SampleTime ts = SampleTime::Discrete(0.1);
  EXPECT_TRUE(DiscreteStateSpace("dss", a, b, c, {}, {}, ts).output(0).feedthrough.empty());
  EXPECT_TRUE(DiscreteStateSpace("dss", a, b, c, Eigen::MatrixXd::Zero(1, 1), {}, ts)
                  .output(0).feedthrough.empty());
  EXPECT_EQ(DiscreteStateSpace("dss", a, b, c, Eigen::MatrixXd::Constant(1, 1, 0.1), {}, ts)
                .output(0).feedthrough,
            std::vector<int>{0});
}

TEST(DiscreteStateSpaceTest, DiscreteStateSpaceMatchesHandIteration) {
  // Input u(t) = [t, 1] sampled at the hits t_k = 0.1 k.
  auto log = Simulate(R"(
file_format: 1
t_end: 2
blocks:
  ramp: {type: ramp}
  one:  {type: constant, value: 1}
  mux:  {type: mux, widths: [1, 1]}
  dss:  {type: discrete_state_space, sample_time: 0.1, A: [[0.9, 0.2], [-0.1, 0.7]],
         B: [[1, 0], [0.5, -1]], C: [[1, -1], [0, 2]], D: [[0, 0.25], [0, 0]], initial: [1, 2]}
connections:
  - ramp.y -> mux.u0
  - one.y -> mux.u1
  - mux.y -> dss.u
log: [dss.y]
)");
  const Eigen::MatrixXd a{{0.9, 0.2}, {-0.1, 0.7}}, b{{1, 0}, {0.5, -1}}, c{{1, -1}, {0, 2}},
      d{{0, 0.25}, {0, 0}};
  Eigen::Vector2d x(1.0, 2.0);
  ASSERT_EQ(log->num_rows(), 21u);
  for (size_t k = 0; k < log->num_rows(); ++k) {
    const Eigen::Vector2d u(0.1 * k, 1.0);
    const Eigen::Vector2d y = c * x + d * u;
    EXPECT_NEAR(log->times()[k], 0.1 * k, 1e-12);
    EXPECT_NEAR(log->value(k, 0), y[0], 1e-12) << k;
    EXPECT_NEAR(log->value(k, 1), y[1], 1e-12) << k;
    x = a * x + b * u;
  }
}

TEST(DiscreteStateSpaceTest, ZohDiscretisationMatchesTheContinuousSystemAtTheHits) {
  // Ad = e^{A T}, Bd = int_0^T e^{A s} ds B, both from exp([[A, B], [0, 0]] T):
  // driven by a constant, the discrete system equals the continuous one at
  // every hit.
  const double ts = 0.25;
  const Eigen::Matrix2d a{{0.0, 1.0}, {-2.0, -0.5}};
  const Eigen::Vector2d b(0.0, 1.0);
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m.topLeftCorner(2, 2) = a;
  m.topRightCorner(2, 1) = b;
  const Eigen::Matrix3d e = (m * ts).exp();
  char yaml[1024];
  std::snprintf(yaml, sizeof yaml, R"(
file_format: 1
t_end: 5
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  u:    {type: constant, value: 1.5}
  cont: {type: state_space, A: [[0, 1], [-2, -0.5]], B: [[0], [1]], C: [[1, 0]], initial: [1, 0]}
  disc: {type: discrete_state_space, sample_time: %.17g, A: [[%.17g, %.17g], [%.17g, %.17g]],
         B: [[%.17g], [%.17g]], C: [[1, 0]], initial: [1, 0]}
connections:
  - u.y -> cont.u
  - u.y -> disc.u
log: [cont.y, disc.y]
)",
                ts, e(0, 0), e(0, 1), e(1, 0), e(1, 1), e(0, 2), e(1, 2));
  auto log = Simulate(yaml);
  const std::vector<double> cont = Column(*log, "cont.y[0]");
  const std::vector<double> disc = Column(*log, "disc.y[0]");
  ASSERT_EQ(cont.size(), 21u);
  for (size_t k = 0; k < cont.size(); ++k) EXPECT_NEAR(disc[k], cont[k], 1e-7) << k;
  EXPECT_GT(std::fabs(cont[4] - cont[0]), 0.1);  // it moved
}

TEST(DiscreteStateSpaceTest, DiscreteStateSpaceNeedsAPositiveSamplePeriod) {
  const char* kDiagram = R"(
file_format: 1
blocks:
  a:   {type: constant, value: 1}
  dss: {type: discrete_state_space, A: 0.5, B: 1, C: 1%s}
connections:
  - a.y -> dss.u
)";
  char text[256];
  std::snprintf(text, sizeof text, kDiagram, "");
  FindDiagnostic(LoadError(text), ErrorKind::kMissingParameter);
  std::snprintf(text, sizeof text, kDiagram, ", sample_time: continuous");
  FindDiagnostic(LoadError(text), ErrorKind::kSampleTime);
  std::snprintf(text, sizeof text, kDiagram, ", sample_time: -0.1");
  FindDiagnostic(LoadError(text), ErrorKind::kSampleTime);
}

TEST(DiscreteStateSpaceTest, DiscreteStateSpaceRejectsInconsistentDimensions) {
  InputError e = LoadError(R"(
file_format: 1
blocks:
  a:   {type: constant, value: 1}
  dss: {type: discrete_state_space, sample_time: 0.1, A: [[0.5, 0], [0, 0.5]], B: [[1], [1]],
        C: [[1, 0]], D: [[0, 1]]}
connections:
  - a.y -> dss.u
)");
  const Diagnostic* d = FindDiagnostic(e, ErrorKind::kWidthMismatch);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->loc.line, 6);
  EXPECT_NE(d->message.find("'D'"), std::string::npos) << d->message;
}

}  // namespace
}  // namespace blockflow
