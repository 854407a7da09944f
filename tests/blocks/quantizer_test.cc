#include "blockflow/blocks/nonlinear/quantizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "block_test_util.h"
#include "event_list_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::EventRun;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::SimulateWithEvents;
using V = std::vector<double>;

TEST(QuantizerTest, RoundsToTheNearestMultipleOfTheIntervalHalvesAwayFromZero) {
  BlockHarness h(std::make_unique<Quantizer>("q", V{0.5}, 6));
  h.SetInput("u", {0.74, 0.76, -0.26, -0.24, 0.25, -0.25});
  EXPECT_EQ(h.Output("y"), (V{0.5, 1.0, -0.5, 0.0, 0.5, -0.5}));
  // The edges of the levels 1, 2, -1, 0, 1, -1: u - q (n + 1/2), u - q (n - 1/2).
  const V g = h.ZeroCrossings();
  const V edges{0.75, 0.25, 1.25, 0.75, -0.25, -0.75, 0.25, -0.25, 0.75, 0.25, -0.25, -0.75};
  const V u{0.74, 0.76, -0.26, -0.24, 0.25, -0.25};
  for (size_t i = 0; i < g.size(); ++i) EXPECT_NEAR(g[i], u[i / 2] - edges[i], 1e-15) << i;
}

TEST(QuantizerTest, HoldsItsLevelUntilTheCrossingThenMovesAsFarAsTheInputJumped) {
  BlockHarness h(std::make_unique<Quantizer>("q", V{0.5}, 1));
  h.SetInput("u", {0.1});
  EXPECT_EQ(h.Output("y"), (V{0.0}));
  h.FreezeModes();
  h.SetInput("u", {0.3});  // past the edge at 0.25, not yet located
  EXPECT_EQ(h.Output("y"), (V{0.0}));
  h.Cross({1, 0});
  EXPECT_EQ(h.Output("y"), (V{0.5}));
  h.SetInput("u", {2.6});  // a jump over four edges, one crossing seen
  h.Cross({1, 0});
  EXPECT_EQ(h.Output("y"), (V{2.5}));
  h.SetInput("u", {-0.9});
  h.Cross({0, -1});
  EXPECT_EQ(h.Output("y"), (V{-1.0}));
}

TEST(QuantizerTest, ARampIsQuantizedWithItsEdgesLocatedAtTheirTimes) {
  // u = t, q = 0.25: the level rises at t = 0.125, 0.375, 0.625, 0.875, and
  // x = integral of y is 0.25 (t - 0.125) + 0.25 (t - 0.375) + ... exactly.
  EventRun run;
  SimulateWithEvents(R"(
file_format: 1
t_end: 1
log_dt: 0.1
solver: {rtol: 1e-10, atol: 1e-12}
blocks:
  ramp: {type: ramp}
  q:    {type: quantizer, interval: 0.25}
  x:    {type: integrator}
connections:
  - ramp.y -> q.u
  - q.y -> x.u
log: [x.y, q.y]
)",
                     run);
  const V edges{0.125, 0.375, 0.625, 0.875};
  ASSERT_EQ(run.events.events.size(), edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    EXPECT_NEAR(run.events.events[i].t, edges[i], 1e-9) << i;
    EXPECT_EQ(run.events.events[i].function, 0);
    EXPECT_EQ(run.events.events[i].direction, 1);
  }
  const V x = Column(*run.log, "x.y[0]");
  const V y = Column(*run.log, "q.y[0]");
  for (size_t k = 0; k < x.size(); ++k) {
    const double t = run.log->times()[k];
    double expected = 0.0;
    for (double edge : edges) expected += t > edge ? 0.25 * (t - edge) : 0.0;
    EXPECT_NEAR(x[k], expected, 1e-8) << "t = " << t;
    EXPECT_NEAR(y[k], 0.25 * std::round(t / 0.25), 1e-12) << "t = " << t;
  }
}

TEST(QuantizerTest, RefusesAnIntervalThatIsNotPositive) {
  EXPECT_THROW(Quantizer("q", V{0.0}, 1), std::invalid_argument);
  InputError e = LoadError(R"(
file_format: 1
blocks:
  a: {type: constant, value: 1}
  q: {type: quantizer, interval: -0.5}
connections:
  - a.y -> q.u
)");
  FindDiagnostic(e, ErrorKind::kOutOfRange);
}

}  // namespace
}  // namespace blockflow
