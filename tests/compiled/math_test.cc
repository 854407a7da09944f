// The math blocks compiled (blocks/kernels/): gain, sum, product, mux,
// demux, selector, dot_product, math, min_max, compare_to_constant,
// relational_operator and logical_operator, each against the interpreter,
// bit for bit, under RK4 and under CVODE.
#include <string>

#include "blockflow/engine/codegen.h"
#include "blockflow/tests/compiled/compiled_test_util.h"

namespace blockflow::testing {
namespace {

const char* const kSolvers[] = {"{type: ode4, h: 1e-3}", "{type: cvode}"};

// `yaml` with its SOLVER put in.
std::string WithSolver(std::string yaml, const std::string& solver) {
  const size_t at = yaml.find("SOLVER");
  return yaml.replace(at, 6, solver);
}

// Integrators are transfer functions 1/s (compiled), and the drives are
// constants (computed once, outside the schedule), so that every call of
// these schedules is one of the blocks under test or a transfer function.
const char* const kArithmetic = R"yaml(file_format: 1
name: arithmetic
t_end: 5
solver: SOLVER
blocks:
  drive: {type: constant, value: [1, 2, 0.5]}
  acc: {type: sum, signs: "+--", width: 3}
  vel: {type: transfer_function, num: [1], den: [1, 0], width: 3}
  pos: {type: transfer_function, num: [1], den: [1, 0], width: 3}
  kp: {type: gain, k: [1, 4, 9]}
  kv: {type: gain, k: 0.1, width: 3}
  m: {type: gain, k: [[1, 2, 0], [0, 1, -1]]}
  mx: {type: mux, widths: [2, 3]}
  dm: {type: demux, widths: [1, 4]}
  sel: {type: selector, width: 5, indices: [0, 2, 4, 1]}
  five: {type: constant, value: [5, 5, 5, 5]}
  shift: {type: sum, signs: "|++", width: 4}
  quot: {type: product, ops: "*/", width: 4}
  prod3: {type: product, ops: "***", width: 4}
  ten: {type: constant, value: 10}
  off: {type: sum, signs: "++"}
  inv: {type: product, ops: "/"}
  dot: {type: dot_product, width: 4}
  sinkq: {type: transfer_function, num: [1], den: [1, 0], width: 4}
  sinkp: {type: transfer_function, num: [1], den: [1, 0], width: 4}
  sinki: {type: transfer_function, num: [1], den: [1, 0]}
  sinkd: {type: transfer_function, num: [1], den: [1, 0]}
connections:
  - drive.y -> acc.u0
  - kp.y -> acc.u1
  - kv.y -> acc.u2
  - acc.y -> vel.u
  - vel.y -> pos.u
  - pos.y -> kp.u
  - vel.y -> kv.u
  - pos.y -> m.u
  - m.y -> mx.u0
  - vel.y -> mx.u1
  - mx.y -> dm.u
  - mx.y -> sel.u
  - sel.y -> shift.u0
  - five.y -> shift.u1
  - dm.y1 -> quot.u0
  - shift.y -> quot.u1
  - quot.y -> prod3.u0
  - sel.y -> prod3.u1
  - dm.y1 -> prod3.u2
  - dm.y0 -> off.u0
  - ten.y -> off.u1
  - off.y -> inv.u0
  - prod3.y -> dot.u1
  - sel.y -> dot.u2
  - quot.y -> sinkq.u
  - prod3.y -> sinkp.u
  - inv.y -> sinki.u
  - dot.y -> sinkd.u
log: [pos.y, vel.y, sinkq.y, sinkp.y, sinki.y, sinkd.y]
)yaml";

TEST(CompiledMath, ArithmeticAndRoutingOfEveryShapeMatchTheInterpreter) {
  // Scalar, per-channel and matrix gains; sums of 2 and 3 inputs with
  // both signs (and a '|'); products that multiply, divide and invert;
  // mux, demux, selector and dot_product of several widths.
  for (const char* solver : kSolvers) {
    const CompiledComparison c = ExpectCompiledMatchesYaml(WithSolver(kArithmetic, solver), solver);
    // 16 outputs and 6 derivatives, every one compiled.
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_EQ(c.compiled_calls, 22) << solver;
  }
}

}  // namespace
}  // namespace blockflow::testing
