// integrator, state_space, the continuous pid and the lookup tables in
// continuous loops, compiled (blocks/kernels/integrator.h, state_space.h,
// pid.h, lookup_1d.h, lookup_2d.h).
#include "blockflow/tests/compiled/compiled_test_util.h"

namespace blockflow::testing {
namespace {

const char* const kSolvers[] = {"{type: ode4, h: 1e-3}", "{type: cvode}"};

TEST(CompiledContinuous, IntegratorsWithAndWithoutLimitsMatchTheInterpreter) {
  // A free integrator of three channels, one held at its limits (a mode
  // per channel), one with a lower limit only, one with a reset:
  // integrators feeding integrators.
  for (const char* solver : kSolvers) {
    const std::string yaml = std::string(
        "file_format: 1\nname: integrators\nt_end: 3\nsolver: ") + solver + "\n"
        "blocks:\n"
        "  src: {type: sine, width: 3, amplitude: [1, 2, 3], frequency: [1, 0.7, 0.4]}\n"
        "  free: {type: integrator, width: 3, initial: [0, 0.1, -0.2]}\n"
        "  held: {type: integrator, width: 3, lower: [-0.2, -0.1, -1e9], upper: [0.2, 0.3, 1e9]}\n"
        "  floor: {type: integrator, width: 3, lower: 0}\n"
        "  again: {type: integrator, width: 3, reset: rising}\n"
        "  pulse: {type: sine, frequency: 0.8}\n"
        "connections:\n  - src.y -> held.u\n  - src.y -> floor.u\n  - held.y -> free.u\n  - free.y -> again.u\n"
        "  - pulse.y -> again.reset\n"
        "log: [free.y, held.y, floor.y, again.y]\n";
    const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, solver);
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_GE(c.compiled_calls, 7) << solver;  // src.y, held.y, free.y and four derivatives
  }
}

TEST(CompiledContinuous, StateSpaceOfEveryShapeMatchesTheInterpreter) {
  // Two inputs and two outputs with a D (feedthrough), a strictly proper
  // oscillator of one input and one output.
  for (const char* solver : kSolvers) {
    const std::string yaml = std::string(
        "file_format: 1\nname: state_space\nt_end: 2\nsolver: ") + solver + "\n"
        "blocks:\n"
        "  src: {type: sine, width: 2, amplitude: [1, 0.5], frequency: [1, 3]}\n"
        "  mimo: {type: state_space, A: [[-1, 2, 0], [-2, -1, 0], [0, 0, -3]], B: [[1, 0], [0, 1], [1, 1]],\n"
        "         C: [[1, 0, 1], [0, 1, 0]], D: [[0.5, 0], [0, -0.25]], initial: [0.1, 0, -0.1]}\n"
        "  kick: {type: sine, frequency: 0.5}\n"
        "  osc: {type: state_space, A: [[0, 1], [-4, -0.4]], B: [[0], [1]], C: [[1, 0]], initial: 1}\n"
        "  sum_in: {type: integrator, width: 2}\n"
        "connections:\n  - src.y -> mimo.u\n  - mimo.y -> sum_in.u\n  - kick.y -> osc.u\n"
        "log: [mimo.y, osc.y, sum_in.y]\n";
    const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, solver);
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_GE(c.compiled_calls, 5) << solver;
  }
}

TEST(CompiledContinuous, PidOfEveryFormAndAntiWindupMatchesTheInterpreter) {
  // Each pid closes a loop around a mass-spring-damper (state_space):
  // parallel and unlimited; ideal, limited, clamping; two channels with
  // back-calculation, setpoint weights and a reset; one with y unconnected.
  const std::string plant =
      "{type: state_space, A: [[0, 1], [-5, -2]], B: [[0], [1]], C: [[1, 0]]}";
  for (const char* solver : kSolvers) {
    const std::string yaml = std::string(
        "file_format: 1\nname: pid\nt_end: 3\nsolver: ") + solver + "\n"
        "blocks:\n"
        "  ref: {type: step, width: 2, time: [0, 0.2], final: [1, -0.5]}\n"
        "  pulse: {type: pulse_generator, period: 1, width_percent: 10, delay: 0.5, amplitude: 2}\n"
        "  pa: {type: pid, P: 20, I: 30, D: 5, N: 50}\n"
        "  pb: {type: pid, form: ideal, P: 12, I: 3, D: 0.5, N: 40, b: 0.8, c: 0, lower: -8, upper: 8,\n"
        "       anti_windup: clamping}\n"
        "  pc: {type: pid, width: 2, P: [20, 10], I: [30, 20], D: [5, 1], N: 50, b: [1, 0.5], c: [0, 1],\n"
        "       lower: [-6, -3], upper: [6, 4], anti_windup: back_calculation, Kb: [5, 2], reset: rising,\n"
        "       initial_integrator: [0.1, 0], initial_filter: [0, 0.2]}\n"
        "  pd: {type: pid, P: 2, I: 1, D: 0.1, N: 20}\n"
        "  plant_a: " + plant + "\n  plant_b: " + plant + "\n"
        "  plant_c: {type: state_space, A: [[0, 1, 0, 0], [-5, -2, 0, 0], [0, 0, 0, 1], [0, 0, -3, -1]],\n"
        "            B: [[0, 0], [1, 0], [0, 0], [0, 1]], C: [[1, 0, 0, 0], [0, 0, 1, 0]]}\n"
        "  plant_d: " + plant + "\n"
        "  one: {type: constant, value: 1}\n"
        "connections:\n"
        "  - one.y -> pa.r\n  - plant_a.y -> pa.y\n  - pa.u -> plant_a.u\n"
        "  - one.y -> pb.r\n  - plant_b.y -> pb.y\n  - pb.u -> plant_b.u\n"
        "  - ref.y -> pc.r\n  - plant_c.y -> pc.y\n  - pc.u -> plant_c.u\n  - pulse.y -> pc.reset\n"
        "  - one.y -> pd.r\n  - pd.u -> plant_d.u\n"
        "log: [pa.u, plant_a.y, pb.u, plant_b.y, pc.u, plant_c.y, pd.u, plant_d.y]\n";
    const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, solver);
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_GE(c.compiled_calls, 14) << solver;
  }
}

TEST(CompiledContinuous, LookupTablesOfEveryInterpolationMatchTheInterpreter) {
  // Sines sweep the tables beyond their ends; every interpolation, linear
  // extrapolation, widths 1 and 2; the outputs feed integrators.
  for (const char* solver : kSolvers) {
    std::string blocks =
        "  u: {type: sine, width: 2, amplitude: [3, 2.5], frequency: [0.7, 1.1], bias: [0.2, -0.1]}\n"
        "  v: {type: sine, width: 2, amplitude: [2, 1.5], frequency: [0.3, 0.9]}\n"
        "  l_ex: {type: lookup_1d, breakpoints: [-1, 0, 0.5, 2], table: [1, -1, 2, 0], extrapolation: linear}\n"
        "  l2_lin: {type: lookup_2d, row_breakpoints: [-1, 0, 2], column_breakpoints: [-1, 1],\n"
        "           table: [[0, 1], [2, -1], [0.5, 3]]}\n"
        "  l2_ex: {type: lookup_2d, row_breakpoints: [-1, 0, 2], column_breakpoints: [-1, 1],\n"
        "          table: [[0, 1], [2, -1], [0.5, 3]], extrapolation: linear}\n"
        "  l2_near: {type: lookup_2d, row_breakpoints: [-1, 0, 2], column_breakpoints: [-1, 0.5, 1],\n"
        "            table: [[0, 1, 2], [2, -1, 0], [0.5, 3, 1]], interpolation: nearest}\n"
        "  i_ex: {type: integrator, width: 2}\n  i2_lin: {type: integrator, width: 2}\n"
        "  i2_ex: {type: integrator, width: 2}\n  i2_near: {type: integrator, width: 2}\n";
    std::string connections =
        "  - u.y -> l_ex.u\n  - l_ex.y -> i_ex.u\n"
        "  - u.y -> l2_lin.u0\n  - v.y -> l2_lin.u1\n  - l2_lin.y -> i2_lin.u\n"
        "  - u.y -> l2_ex.u0\n  - v.y -> l2_ex.u1\n  - l2_ex.y -> i2_ex.u\n"
        "  - u.y -> l2_near.u0\n  - v.y -> l2_near.u1\n  - l2_near.y -> i2_near.u\n";
    std::string log = "[i_ex.y, i2_lin.y, i2_ex.y, i2_near.y";
    for (const char* interpolation : {"linear", "nearest", "below", "above"}) {
      const std::string id = std::string("l_") + interpolation;
      blocks += "  " + id + ": {type: lookup_1d, breakpoints: [-1, 0, 0.5, 2], table: [1, -1, 2, 0],"
                " interpolation: " + interpolation + "}\n  i" + id + ": {type: integrator, width: 2}\n";
      connections += "  - u.y -> " + id + ".u\n  - " + id + ".y -> i" + id + ".u\n";
      log += ", i" + id + ".y";
    }
    const std::string yaml = std::string("file_format: 1\nname: tables\nt_end: 4\nsolver: ") + solver +
                             "\nblocks:\n" + blocks + "connections:\n" + connections + "log: " + log + "]\n";
    const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, solver);
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_GE(c.compiled_calls, 18) << solver;  // 2 sines, 8 tables, 8 derivatives
  }
}

}  // namespace
}  // namespace blockflow::testing
