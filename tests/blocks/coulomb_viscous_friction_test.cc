#include "blockflow/blocks/nonlinear/coulomb_viscous_friction.h"

#include <gtest/gtest.h>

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

TEST(CoulombViscousFrictionTest, IsSignTimesGainAbsPlusOffsetAndZeroAtZero) {
  // offset 0.5, gain 2: y = sign(u) (2 |u| + 0.5).
  BlockHarness h(std::make_unique<CoulombViscousFriction>("f", V{0.5}, V{2.0}, 4));
  h.SetInput("u", {-2.0, 0.0, 3.0, 1e-3});
  EXPECT_EQ(h.Output("y"), (V{-4.5, 0.0, 6.5, 2.0 * 1e-3 + 0.5}));
  EXPECT_EQ(h.ZeroCrossings(), (V{-2.0, 0.0, 3.0, 1e-3}));
}

TEST(CoulombViscousFrictionTest, KeepsItsSideOfTheJumpUntilTheCrossing) {
  BlockHarness h(std::make_unique<CoulombViscousFriction>("f", V{0.5}, V{2.0}, 1));
  h.SetInput("u", {0.2});
  EXPECT_DOUBLE_EQ(h.Output("y")[0], 0.9);
  h.FreezeModes();
  h.SetInput("u", {-0.1});  // past zero, not yet located: still the + branch
  EXPECT_DOUBLE_EQ(h.Output("y")[0], 0.3);
  h.Cross({-1});
  EXPECT_DOUBLE_EQ(h.Output("y")[0], -0.7);
}

TEST(CoulombViscousFrictionTest, TheJumpAtZeroIsLocatedAndIntegratedExactly) {
  // u = t - 0.7, offset 0.5, gain 2: the friction jumps at t = 0.7, and its
  // integral is x = t^2 - 1.9 t before and t^2 - 0.9 t - 0.7 after.
  EventRun run;
  SimulateWithEvents(R"(
file_format: 1
t_end: 2
log_dt: 0.25
solver: {rtol: 1e-10, atol: 1e-12}
blocks:
  v: {type: ramp, initial_output: -0.7}
  f: {type: coulomb_viscous_friction, offset: 0.5, gain: 2}
  x: {type: integrator}
connections:
  - v.y -> f.u
  - f.y -> x.u
log: [x.y]
)",
                     run);
  ASSERT_EQ(run.events.events.size(), 1u);
  EXPECT_NEAR(run.events.events[0].t, 0.7, 1e-9);
  EXPECT_EQ(run.events.events[0].direction, 1);
  const V x = Column(*run.log, "x.y[0]");
  ASSERT_EQ(x.size(), 9u);
  for (size_t k = 0; k < x.size(); ++k) {
    const double t = run.log->times()[k];
    const double expected = t < 0.7 ? t * t - 1.9 * t : t * t - 0.9 * t - 0.7;
    EXPECT_NEAR(x[k], expected, 1e-8) << "t = " << t;
  }
}

TEST(CoulombViscousFrictionTest, RefusesNegativeFriction) {
  EXPECT_THROW(CoulombViscousFriction("f", V{-0.5}, V{1.0}, 1), std::invalid_argument);
  EXPECT_THROW(CoulombViscousFriction("f", V{0.5}, V{-1.0}, 1), std::invalid_argument);
  InputError e = LoadError(R"(
file_format: 1
blocks:
  a: {type: constant, value: 1}
  f: {type: coulomb_viscous_friction, offset: -1}
connections:
  - a.y -> f.u
)");
  FindDiagnostic(e, ErrorKind::kOutOfRange);
}

}  // namespace
}  // namespace blockflow
