// The sources compiled (blocks/kernels/step.h, sine.h, ramp.h, clock.h,
// constant.h, chirp.h, pulse_generator.h, signal_generator.h,
// piecewise.h): each feeds an integrator, so that its outputs are
// evaluated at every solver stage.
#include "blockflow/tests/compiled/compiled_test_util.h"

namespace blockflow::testing {
namespace {

const char* const kSolvers[] = {"{type: ode4, h: 1e-3}", "{type: cvode}"};

std::string Diagram(const char* solver, const std::string& blocks, const std::string& connections,
                    const std::string& log) {
  return std::string("file_format: 1\nname: sources\nt_end: 2\nsolver: ") + solver + "\nblocks:\n" + blocks +
         "connections:\n" + connections + "log: " + log + "\n";
}

TEST(CompiledSources, SmoothSourcesAndTheirDerivativesMatchTheInterpreter) {
  // Every output port of sine and chirp, widths 1 to 3, a phase and a bias,
  // a ramp that starts late, the clock, a constant beside them.
  for (const char* solver : kSolvers) {
    const std::string yaml = Diagram(
        solver,
        "  s1: {type: sine, amplitude: 2, frequency: 1.5}\n"
        "  s3: {type: sine, width: 3, amplitude: [1, 2, 3], frequency: [1, 2, 0.5], phase: [0, 1, -2],\n"
        "       bias: [0.5, 0, -1]}\n"
        "  ch: {type: chirp, width: 2, amplitude: [1, 0.5], initial_frequency: [0.1, 1], target_time: [2, 1],\n"
        "       target_frequency: [2, 0.2]}\n"
        "  rp: {type: ramp, width: 2, slope: [1, -2], start_time: [0, 0.7], initial_output: [0.5, 1]}\n"
        "  clk: {type: clock}\n"
        "  k: {type: constant, value: [1, 2, 3]}\n"
        "  i_s1: {type: integrator}\n  i_s3: {type: integrator, width: 3}\n  i_s3d: {type: integrator, width: 3}\n"
        "  i_s3dd: {type: integrator, width: 3}\n  i_ch: {type: integrator, width: 2}\n"
        "  i_chd: {type: integrator, width: 2}\n  i_chdd: {type: integrator, width: 2}\n"
        "  i_rp: {type: integrator, width: 2}\n  i_clk: {type: integrator}\n  i_k: {type: integrator, width: 3}\n",
        "  - s1.y -> i_s1.u\n  - s3.y -> i_s3.u\n  - s3.ydot -> i_s3d.u\n  - s3.yddot -> i_s3dd.u\n"
        "  - ch.y -> i_ch.u\n  - ch.ydot -> i_chd.u\n  - ch.yddot -> i_chdd.u\n  - rp.y -> i_rp.u\n"
        "  - clk.y -> i_clk.u\n  - k.y -> i_k.u\n",
        "[i_s1.y, i_s3.y, i_s3d.y, i_s3dd.y, i_ch.y, i_chd.y, i_chdd.y, i_rp.y, i_clk.y, i_k.y]");
    const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, solver);
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    // 9 source outputs and 10 integrators' derivatives.
    EXPECT_GE(c.compiled_calls, 19) << solver;
  }
}

TEST(CompiledSources, SourcesWithModesMatchTheInterpreter) {
  // The step's, the pulses', the square's and the sawtooth's jumps are
  // modes; piecewise is a function of t alone.
  for (const char* solver : kSolvers) {
    const std::string yaml = Diagram(
        solver,
        "  st: {type: step, width: 3, time: [0, 0.5, 1.25], initial: [0, 1, 2], final: [1, -1, 0.5]}\n"
        "  pg: {type: pulse_generator, width: 2, amplitude: [1, 2], period: [0.3, 0.5], width_percent: [50, 20],\n"
        "       delay: [0, 0.1]}\n"
        "  sq: {type: signal_generator, wave: square, amplitude: 2, frequency: [1.5, 2.5]}\n"
        "  saw: {type: signal_generator, wave: sawtooth, amplitude: [1, 3], frequency: 2}\n"
        "  sn: {type: signal_generator, wave: sine, amplitude: 1, frequency: [6, 12], units: rad/s}\n"
        "  pw: {type: piecewise, points: [[0, 1, 2], [0.5, -1, 0], [1.2, 3, 1]]}\n"
        "  i_st: {type: integrator, width: 3}\n  i_std: {type: integrator, width: 3}\n"
        "  i_pg: {type: integrator, width: 2}\n  i_sq: {type: integrator, width: 2}\n"
        "  i_saw: {type: integrator, width: 2}\n  i_sn: {type: integrator, width: 2}\n"
        "  i_pw: {type: integrator, width: 2}\n  i_pwd: {type: integrator, width: 2}\n",
        "  - st.y -> i_st.u\n  - st.ydot -> i_std.u\n  - pg.y -> i_pg.u\n  - sq.y -> i_sq.u\n"
        "  - saw.y -> i_saw.u\n  - sn.y -> i_sn.u\n  - pw.y -> i_pw.u\n  - pw.yddot -> i_pwd.u\n",
        "[i_st.y, i_std.y, i_pg.y, i_sq.y, i_saw.y, i_sn.y, i_pw.y, i_pwd.y]");
    const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, solver);
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_GE(c.compiled_calls, 16) << solver;
  }
}

}  // namespace
}  // namespace blockflow::testing
