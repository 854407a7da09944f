// The paper's blocks compiled (blocks/kernels/quadrotor_attitude.h, leso.h,
// shaping_filter.h, mixer.h, rotors.h, neso.h, itae.h).
#include "blockflow/tests/compiled/compiled_test_util.h"

namespace blockflow::testing {
namespace {

const char* const kSolvers[] = {"{type: ode4, h: 1e-3}", "{type: cvode}"};

TEST(CompiledQuadrotor, Figure3HasNoInterpretedCall) {
  // diagrams/fig3_smc_leso.yaml: the law and the noise are discrete, so the
  // schedule is the plant, the observer and the gust filter.
  for (const char* solver : {"ode4", "cvode"}) {
    LoadOptions options;
    options.sets = {std::string("solver.type=") + solver};
    if (std::string(solver) == "ode4") options.sets.push_back("solver.h=1e-3");
    LoadedDiagram d = LoadDiagram(std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/fig3_smc_leso.yaml",
                                  BuiltinBlockRegistry(), options);
    const CompiledComparison c = ExpectCompiledMatches(d, solver);
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_EQ(c.compiled_calls, 5) << solver;
  }
}

TEST(CompiledQuadrotor, ContinuousAirframeWithLaggedRotorsMatchesTheInterpreter) {
  // A continuous command drives the mixer, so the mixer and the rotors are
  // in the schedule; the rotors have a motor lag (their speeds are states),
  // the plant true inertias other than nominal, an observer of each kind,
  // and two cost integrals (one with u unconnected).
  for (const char* solver : kSolvers) {
    const std::string yaml = std::string(
        "file_format: 1\nname: airframe\nt_end: 2\nsolver: ") + solver + "\n"
        "blocks:\n"
        "  cmd: {type: sine, width: 4, amplitude: [1, 0.01, 0.02, 0.005], frequency: [0.5, 1, 1.5, 2],\n"
        "        bias: [18.8, 0.01, 0, 0]}\n"
        "  gust: {type: sine, width: 3, amplitude: [1, 2, 3], frequency: [3, 2, 1]}\n"
        "  mixer: {type: mixer, l: 0.2, kT: 2.5e-5, kM: 1.2e-6, omega_min: 100, omega_max: 1000}\n"
        "  rotors: {type: rotors, l: 0.2, kT: 2.5e-5, kM: 1.2e-6, tau_motor: 0.05, initial_omega: [400, 410, 420, 430]}\n"
        "  plant: {type: quadrotor_attitude, Ixx: 0.094, Iyy: 0.094, Izz: 0.086, inertia_scale: [1.1, 0.9, 1.2],\n"
        "          initial_angles: [0.1, -0.2, 0.3], initial_rates: 0.05}\n"
        "  wind: {type: shaping_filter, width: 3, tau_s: [3.2, 2, 1], rho: 0.5, d0: [0.1, 0, -0.1]}\n"
        "  leso: {type: leso, width: 3, omega_o: [40, 30, 20], b: [10.6, 10.6, 11.6]}\n"
        "  neso: {type: neso, width: 3, beta1: 100, beta2: [300, 200, 100], beta3: 1000, alpha1: 0.5,\n"
        "         alpha2: [0.25, 0.3, 0.2], delta: 0.01, b0: 10.6}\n"
        "  cost: {type: itae, w1: 1, w2: 0.5}\n"
        "  thrust_cost: {type: itae, w1: 2, w2: 1}\n"
        "connections:\n"
        "  - cmd.y -> mixer.U\n  - mixer.omega -> rotors.omega\n  - rotors.tau -> plant.tau\n"
        "  - gust.y -> wind.q\n  - wind.d -> plant.d\n"
        "  - plant.angles -> leso.y\n  - rotors.tau -> leso.u\n"
        "  - plant.angles -> neso.y\n  - rotors.tau -> neso.u\n"
        "  - plant.rates -> cost.e\n  - plant.accel -> cost.u\n  - rotors.U -> thrust_cost.e\n"
        "log: [plant.angles, plant.rates, plant.accel, rotors.U, leso.z, neso.z, cost.J, cost.per_channel,\n"
        "      thrust_cost.J, wind.d]\n";
    const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, solver);
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_GE(c.compiled_calls, 14) << solver;
  }
}

TEST(CompiledQuadrotor, RotorsWithoutLagFeedThroughInTheSchedule) {
  // Without a motor lag the rotors' outputs feed through from the mixer's,
  // and both are evaluated at every solver stage; a discrete leso beside a
  // continuous one keeps its estimate out of the schedule.
  for (const char* solver : kSolvers) {
    const std::string yaml = std::string(
        "file_format: 1\nname: direct\nt_end: 1\nsolver: ") + solver + "\n"
        "blocks:\n"
        "  cmd: {type: sine, width: 4, amplitude: [0.5, 0.02, 0.01, 0.01], frequency: [1, 2, 3, 4],\n"
        "        bias: [18.8, 0, 0, 0]}\n"
        "  mixer: {type: mixer, omega_max: 880}\n"
        "  rotors: {type: rotors}\n"
        "  plant: {type: quadrotor_attitude}\n"
        "  observer: {type: leso, width: 3, omega_o: 40, b: [10.6, 10.6, 11.6]}\n"
        "  sampled: {type: leso, width: 3, omega_o: 40, b: 10.6, mode: discrete, sample_time: 0.01}\n"
        "connections:\n"
        "  - cmd.y -> mixer.U\n  - mixer.omega -> rotors.omega\n  - rotors.tau -> plant.tau\n"
        "  - plant.angles -> observer.y\n  - rotors.tau -> observer.u\n"
        "  - plant.angles -> sampled.y\n  - rotors.tau -> sampled.u\n"
        "log: [plant.angles, plant.accel, rotors.U, observer.z, sampled.z]\n";
    const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, solver);
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_GE(c.compiled_calls, 6) << solver;
  }
}

}  // namespace
}  // namespace blockflow::testing
