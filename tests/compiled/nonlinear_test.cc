// The nonlinear blocks compiled (blocks/kernels/): saturation, dead_zone,
// sign, abs, switch, relay, quantizer, coulomb_viscous_friction,
// hit_crossing and multiport_switch, each against the interpreter, bit for
// bit, under RK4 and under CVODE. Their outputs read their modes, which
// the crossings of these oscillators switch.
#include <filesystem>
#include <fstream>
#include <string>

#include "blockflow/tests/compiled/compiled_test_util.h"

namespace blockflow::testing {
namespace {

const char* const kSolvers[] = {"{type: ode4, h: 1e-3}", "{type: cvode}"};

// `yaml` with its SOLVER put in.
std::string WithSolver(std::string yaml, const std::string& solver) {
  const size_t at = yaml.find("SOLVER");
  return yaml.replace(at, 6, solver);
}

// Two oscillators (w = 1, 2) whose position feeds back through a
// saturation; integrators are transfer functions 1/s (compiled) and the
// drives constants (outside the schedule), so that every call is one of
// the blocks under test, a math block or a transfer function.
const char* const kNonlinear = R"yaml(file_format: 1
name: nonlinear
t_end: 8
solver: SOLVER
blocks:
  drive: {type: constant, value: [1, 1]}
  sat: {type: saturation, lower: 0.1, upper: [1.5, 0.4], width: 2}
  kp: {type: gain, k: [1, 4]}
  acc: {type: sum, signs: "+-", width: 2}
  vel: {type: transfer_function, num: [1], den: [1, 0], width: 2}
  pos: {type: transfer_function, num: [1], den: [1, 0], width: 2}
  dz: {type: dead_zone, start: -0.2, end: [0.3, 0.1], width: 2}
  sg: {type: sign, width: 2}
  ab: {type: abs, width: 2}
  sw_ge: {type: switch, criterion: ge, threshold: 0.5, width: 2}
  sw_gt: {type: switch, criterion: gt, threshold: [0, 0.1], width: 2}
  sw_ne: {type: switch, criterion: ne, width: 2}
  rl: {type: relay, on_point: 0.3, off_point: -0.3, on_value: [2, 3], off_value: -1, width: 2}
  qz: {type: quantizer, interval: [0.25, 0.1], width: 2}
  cf: {type: coulomb_viscous_friction, offset: 0.5, gain: [1, 2], width: 2}
  hc: {type: hit_crossing, offset: 0.5, direction: rising, width: 2}
  first: {type: selector, width: 2, indices: [0]}
  twice: {type: gain, k: 2}
  one: {type: constant, value: 1}
  control: {type: sum, signs: "++"}
  mp_one: {type: multiport_switch, inputs: 3, indexing: one_based, out_of_range: clip, width: 2}
  mp_zero: {type: multiport_switch, inputs: 2, indexing: zero_based, out_of_range: clip, width: 2}
  all: {type: mux, widths: [2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2]}
  sink: {type: transfer_function, num: [1], den: [1, 0], width: 28}
connections:
  - pos.y -> sat.u
  - sat.y -> kp.u
  - drive.y -> acc.u0
  - kp.y -> acc.u1
  - acc.y -> vel.u
  - vel.y -> pos.u
  - vel.y -> dz.u
  - vel.y -> sg.u
  - vel.y -> ab.u
  - pos.y -> sw_ge.u1
  - pos.y -> sw_ge.u2
  - vel.y -> sw_ge.u3
  - pos.y -> sw_gt.u1
  - vel.y -> sw_gt.u2
  - dz.y -> sw_gt.u3
  - ab.y -> sw_ne.u1
  - dz.y -> sw_ne.u2
  - pos.y -> sw_ne.u3
  - vel.y -> rl.u
  - pos.y -> qz.u
  - vel.y -> cf.u
  - pos.y -> hc.u
  - pos.y -> first.u
  - first.y -> twice.u
  - twice.y -> control.u0
  - one.y -> control.u1
  - control.y -> mp_one.control
  - pos.y -> mp_one.u0
  - vel.y -> mp_one.u1
  - qz.y -> mp_one.u2
  - twice.y -> mp_zero.control
  - vel.y -> mp_zero.u0
  - cf.y -> mp_zero.u1
  - sat.y -> all.u0
  - dz.y -> all.u1
  - sg.y -> all.u2
  - ab.y -> all.u3
  - sw_ge.y -> all.u4
  - sw_gt.y -> all.u5
  - sw_ne.y -> all.u6
  - rl.y -> all.u7
  - qz.y -> all.u8
  - cf.y -> all.u9
  - hc.y -> all.u10
  - hc.count -> all.u11
  - mp_one.y -> all.u12
  - mp_zero.y -> all.u13
  - all.y -> sink.u
log: [pos.y, vel.y, sink.y]
)yaml";

TEST(CompiledNonlinear, EveryModeHeldBlockMatchesTheInterpreter) {
  // Scalar and per-channel limits, the three criteria of switch, both
  // indexings of multiport_switch, both outputs of hit_crossing.
  for (const char* solver : kSolvers) {
    const CompiledComparison c = ExpectCompiledMatchesYaml(WithSolver(kNonlinear, solver), solver);
    // 22 outputs and 3 derivatives, every one compiled.
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_EQ(c.compiled_calls, 25) << solver;
  }
}

// An enabled subsystem's blocks run inside their group's condition in the
// compiled schedule; a relay enables it. Its blocks hold a selector (whose
// statement declares its table of indices) and a saturation.
const char* const kGatedInner = R"yaml(file_format: 1
name: inner
inputs: {u: m.u0}
outputs: {y: i.y}
blocks:
  c: {type: constant, value: 0.3}
  m: {type: mux, widths: [1, 1]}
  sel: {type: selector, width: 2, indices: [1, 0, 1]}
  g: {type: gain, k: [1, 2, 3]}
  s: {type: saturation, lower: -0.5, upper: 0.8, width: 3}
  i: {type: transfer_function, num: [1], den: [1, 0], width: 3}
connections:
  - c.y -> m.u1
  - m.y -> sel.u
  - sel.y -> g.u
  - g.y -> s.u
  - s.y -> i.u
)yaml";

const char* const kGated = R"yaml(file_format: 1
name: gated
t_end: 8
solver: SOLVER
blocks:
  drive: {type: constant, value: 1}
  acc: {type: sum, signs: "+-"}
  vel: {type: transfer_function, num: [1], den: [1, 0]}
  pos: {type: transfer_function, num: [1], den: [1, 0]}
  rl: {type: relay, on_point: 0.5, off_point: -0.5, on_value: 1, off_value: 0}
  inner: {type: enabled_subsystem, file: inner.yaml}
connections:
  - drive.y -> acc.u0
  - pos.y -> acc.u1
  - acc.y -> vel.u
  - vel.y -> pos.u
  - vel.y -> rl.u
  - rl.y -> inner.enable
  - pos.y -> inner.u
log: [pos.y, inner.y]
)yaml";

TEST(CompiledNonlinear, BlocksOfAnEnabledSubsystemMatchTheInterpreter) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "blockflow_compiled_gated";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "inner.yaml") << kGatedInner;
  for (const char* solver : kSolvers) {
    std::ofstream(dir / "gated.yaml") << WithSolver(kGated, solver);
    const LoadedDiagram d = LoadDiagram((dir / "gated.yaml").string(), BuiltinBlockRegistry());
    const CompiledComparison c = ExpectCompiledMatches(d, solver);
    // acc, vel, pos and the inner m, sel, g, s; 3 derivatives (rl drives
    // the enable only, which is read at major steps).
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_EQ(c.compiled_calls, 10) << solver;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace blockflow::testing
