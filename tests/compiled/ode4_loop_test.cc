// ode4's steps compiled into the library (blockflow_compiled_ode4,
// engine/compiled_abi.h): the same numbers as the integrator's own steps,
// and a step that is not finite fails as it fails interpreted.
#include "blockflow/tests/compiled/compiled_test_util.h"

namespace blockflow::testing {
namespace {

TEST(CompiledOde4, AStateThatBlowsUpFailsAsInterpreted) {
  // x' = x^2, x(0) = 1: x = 1/(1 - t), which no step survives past t = 1.
  // The compiled loop leaves the step whose state is not finite to the
  // integrator, and the run fails at the same time, in the same block and
  // with the same message.
  const char* yaml = R"(
file_format: 1
name: blow_up
t_end: 2
solver: {type: ode4, h: 1e-3}
blocks:
  x: {type: integrator, initial: 1}
  sq: {type: product, ops: "**"}
connections: [x.y -> sq.u0, x.y -> sq.u1, sq.y -> x.u]
log: [x.y]
)";
  const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, "blow_up");
  EXPECT_NE(c.failure.find("simulation failed at t = 1.0"), std::string::npos) << c.failure;
  EXPECT_GT(c.rows, 10u);
}

TEST(CompiledOde4, LongAndShortIntervalsMatch) {
  // Steps of an interval that h does not divide, intervals of one step,
  // and more states than fit the loop's own arrays (65).
  const std::string yaml = LagChainYaml("name: many\nt_end: 1\nsolver: {type: ode4, h: 0.0007}\nlog_dt: 0.0003\n",
                                        65, 0.01, "[tf_64.y, tf_3.y]");
  const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, "many");
  EXPECT_EQ(c.failure, "");
}

TEST(CompiledOde4, CrossingsStopTheStepsWhereTheIntegratorStops) {
  // A relay with hysteresis drives an integrator, and a step source starts
  // it: crossings are checked after every step, and the relay's stop the
  // interval inside it, at a step end, with ode4's h not dividing the
  // intervals. The same steps, evaluations and crossings both ways, and
  // the same log.
  const char* yaml = R"(
file_format: 1
name: relay
t_end: 3
log_dt: 0.1
solver: {type: ode4, h: 0.0013}
blocks:
  go: {type: step, time: 0.05, initial: 0, final: 1}
  r: {type: relay, on_point: 0.3, off_point: -0.3, on_value: -1, off_value: 1}
  p: {type: product, ops: "**"}
  x: {type: integrator}
connections: [x.y -> r.u, r.y -> p.u0, go.y -> p.u1, p.y -> x.u]
log: [x.y, r.y]
)";
  LoadedDiagram d = LoadDiagramFromString(yaml, "relay.yaml", BuiltinBlockRegistry());
  const SolverStats stats[2] = {RunStats(d, false), RunStats(d, true)};
  EXPECT_EQ(stats[0].steps, stats[1].steps);
  EXPECT_EQ(stats[0].rhs_evaluations, stats[1].rhs_evaluations);
  EXPECT_EQ(stats[0].zero_crossings, stats[1].zero_crossings);
  EXPECT_GE(stats[0].zero_crossings, 5);  // the step, and the relay's four switches
  ExpectCompiledMatches(d, "relay");
}

TEST(CompiledOde4, AfterAStepFiresItsCrossingIsNotCheckedAndNothingChanges) {
  // The step's crossing is checked at every step end until it fires, then
  // no more in the compiled steps (Block::ZeroCrossingsSpent): the same
  // steps, crossings and log both ways.
  const char* yaml = R"(
file_format: 1
name: spent
t_end: 1
log_dt: 0.05
solver: {type: ode4, h: 0.0007}
blocks:
  go: {type: step, width: 2, time: [0.1, 0.33], initial: 0, final: [1, -2]}
  a: {type: transfer_function, width: 2, num: [1], den: [0.1, 1]}
connections: [go.y -> a.u]
log: [a.y]
)";
  LoadedDiagram d = LoadDiagramFromString(yaml, "spent.yaml", BuiltinBlockRegistry());
  const SolverStats stats[2] = {RunStats(d, false), RunStats(d, true)};
  EXPECT_EQ(stats[0].steps, stats[1].steps);
  EXPECT_EQ(stats[0].zero_crossings, stats[1].zero_crossings);
  EXPECT_EQ(stats[0].zero_crossings, 2);
  ExpectCompiledMatches(d, "spent");
}

}  // namespace
}  // namespace blockflow::testing
