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
  std::string yaml =
      "file_format: 1\nname: many\nt_end: 1\nsolver: {type: ode4, h: 0.0007}\nlog_dt: 0.0003\n"
      "blocks:\n  src: {type: sine, frequency: 2}\n";
  std::string wires = "connections:\n  - src.y -> tf_0.u\n";
  for (int i = 0; i < 65; ++i) {
    yaml += "  tf_" + std::to_string(i) + ": {type: transfer_function, num: [1], den: [" +
            std::to_string(0.01 * (i + 1)) + ", 1]}\n";
    if (i > 0) wires += "  - tf_" + std::to_string(i - 1) + ".y -> tf_" + std::to_string(i) + ".u\n";
  }
  yaml += wires + "log: [tf_64.y, tf_3.y]\n";
  const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, "many");
  EXPECT_EQ(c.failure, "");
}

}  // namespace
}  // namespace blockflow::testing
