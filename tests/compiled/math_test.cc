// The math blocks compiled (blocks/kernels/): gain, sum, product, mux,
// demux, selector, dot_product, math, min_max, compare_to_constant,
// relational_operator and logical_operator, each against the interpreter,
// bit for bit, under RK4 and under CVODE.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "blockflow/blocks/continuous/transfer_function.h"
#include "blockflow/blocks/math/compare_to_constant.h"
#include "blockflow/blocks/math/logical_operator.h"
#include "blockflow/blocks/math/mux.h"
#include "blockflow/blocks/math/relational_operator.h"
#include "blockflow/blocks/math/sum.h"
#include "blockflow/blocks/nonlinear/quantizer.h"
#include "blockflow/blocks/sources/constant.h"
#include "blockflow/engine/codegen.h"
#include "blockflow/engine/diagram_builder.h"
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

// pos = 1 - cos t in [0, 2] and vel = sin t; every function of math that
// never fails, and sqrt, which checks its domain (inside it here).
const char* const kFunctions = R"yaml(file_format: 1
name: functions
t_end: 4
solver: SOLVER
blocks:
  drive: {type: constant, value: 1}
  acc: {type: sum, signs: "+-"}
  vel: {type: transfer_function, num: [1], den: [1, 0]}
  pos: {type: transfer_function, num: [1], den: [1, 0]}
  uv: {type: mux, widths: [1, 1]}
  vu: {type: mux, widths: [1, 1]}
  small: {type: gain, k: 0.5, width: 2}
  divisor: {type: constant, value: [0.7, -0.4]}
  f_exp: {type: math, function: exp, width: 2}
  f_square: {type: math, function: square, width: 2}
  f_sin: {type: math, function: sin, width: 2}
  f_cos: {type: math, function: cos, width: 2}
  f_tan: {type: math, function: tan, width: 2}
  f_atan: {type: math, function: atan, width: 2}
  f_atan2: {type: math, function: atan2, width: 2}
  f_sinh: {type: math, function: sinh, width: 2}
  f_cosh: {type: math, function: cosh, width: 2}
  f_tanh: {type: math, function: tanh, width: 2}
  f_hypot: {type: math, function: hypot, width: 2}
  f_mod: {type: math, function: mod, width: 2}
  f_sqrt: {type: math, function: sqrt, width: 2}
  all: {type: mux, widths: [2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2]}
  sink: {type: transfer_function, num: [1], den: [1, 0], width: 26}
connections:
  - drive.y -> acc.u0
  - pos.y -> acc.u1
  - acc.y -> vel.u
  - vel.y -> pos.u
  - pos.y -> uv.u0
  - vel.y -> uv.u1
  - vel.y -> vu.u0
  - pos.y -> vu.u1
  - uv.y -> small.u
  - small.y -> f_exp.u
  - uv.y -> f_square.u
  - uv.y -> f_sin.u
  - uv.y -> f_cos.u
  - small.y -> f_tan.u
  - uv.y -> f_atan.u
  - uv.y -> f_atan2.u
  - vu.y -> f_atan2.v
  - small.y -> f_sinh.u
  - small.y -> f_cosh.u
  - uv.y -> f_tanh.u
  - uv.y -> f_hypot.u
  - vu.y -> f_hypot.v
  - uv.y -> f_mod.u
  - divisor.y -> f_mod.v
  - f_hypot.y -> f_sqrt.u
  - f_exp.y -> all.u0
  - f_square.y -> all.u1
  - f_sin.y -> all.u2
  - f_cos.y -> all.u3
  - f_tan.y -> all.u4
  - f_atan.y -> all.u5
  - f_atan2.y -> all.u6
  - f_sinh.y -> all.u7
  - f_cosh.y -> all.u8
  - f_tanh.y -> all.u9
  - f_hypot.y -> all.u10
  - f_mod.y -> all.u11
  - f_sqrt.y -> all.u12
  - all.y -> sink.u
log: [pos.y, vel.y, sink.y]
)yaml";

TEST(CompiledMath, TheFunctionsAreCompiledAndMatch) {
  for (const char* solver : kSolvers) {
    const CompiledComparison c = ExpectCompiledMatchesYaml(WithSolver(kFunctions, solver), solver);
    // acc, vel, pos, uv, vu, small, 13 functions and all; 3 derivatives.
    // sqrt checks its domain: compiled, and interpreted only outside it.
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_EQ(c.compiled_calls, 23) << solver;
  }
}

// Two oscillators, pos_i = (1 - cos(w_i t)) / w_i^2 and vel_i = sin(w_i t)
// / w_i with w = 1, 2, whose crossings switch the modes of min_max and of
// the orderings; ~= reads its inputs. (ExpectEqualityAndNand builds == and
// NAND in C++.)
const char* const kLogic = R"yaml(file_format: 1
name: logic
t_end: 6
solver: SOLVER
blocks:
  drive: {type: constant, value: [1, 1]}
  acc: {type: sum, signs: "+-", width: 2}
  vel: {type: transfer_function, num: [1], den: [1, 0], width: 2}
  pos: {type: transfer_function, num: [1], den: [1, 0], width: 2}
  kp: {type: gain, k: [1, 4]}
  nv: {type: gain, k: -1, width: 2}
  four: {type: mux, widths: [2, 2]}
  mm1: {type: min_max, function: max, inputs: 1, width: 4}
  mm3: {type: min_max, function: min, inputs: 3, width: 2}
  c1: {type: compare_to_constant, operator: "<=", constant: 0.5, width: 2}
  c2: {type: compare_to_constant, operator: "!=", constant: [0, 0], width: 2}
  c3: {type: compare_to_constant, operator: "~=", constant: 0.25, width: 2}
  r1: {type: relational_operator, operator: ">", width: 2}
  r2: {type: relational_operator, operator: "~=", width: 2}
  r3: {type: relational_operator, operator: "!=", width: 2}
  l_and: {type: logical_operator, operator: AND, width: 2}
  l_or: {type: logical_operator, operator: OR, inputs: 3, width: 2}
  l_or2: {type: logical_operator, operator: OR, width: 2}
  l_nor: {type: logical_operator, operator: NOR, width: 2}
  l_xor: {type: logical_operator, operator: XOR, inputs: 3, width: 2}
  l_not: {type: logical_operator, operator: NOT, width: 2}
  all: {type: mux, widths: [1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2]}
  sink: {type: transfer_function, num: [1], den: [1, 0], width: 27}
connections:
  - drive.y -> acc.u0
  - kp.y -> acc.u1
  - acc.y -> vel.u
  - vel.y -> pos.u
  - pos.y -> kp.u
  - vel.y -> nv.u
  - pos.y -> four.u0
  - vel.y -> four.u1
  - four.y -> mm1.u0
  - pos.y -> mm3.u0
  - vel.y -> mm3.u1
  - nv.y -> mm3.u2
  - pos.y -> c1.u
  - pos.y -> c2.u
  - vel.y -> c3.u
  - pos.y -> r1.u1
  - vel.y -> r1.u2
  - pos.y -> r2.u1
  - pos.y -> r2.u2
  - vel.y -> r3.u1
  - nv.y -> r3.u2
  - c1.y -> l_and.u0
  - r1.y -> l_and.u1
  - c1.y -> l_or.u0
  - c3.y -> l_or.u1
  - r1.y -> l_or.u2
  - c1.y -> l_or2.u0
  - r1.y -> l_or2.u1
  - c2.y -> l_nor.u0
  - r1.y -> l_nor.u1
  - c1.y -> l_xor.u0
  - r1.y -> l_xor.u1
  - r3.y -> l_xor.u2
  - c1.y -> l_not.u0
  - mm1.y -> all.u0
  - mm3.y -> all.u1
  - c1.y -> all.u2
  - c2.y -> all.u3
  - c3.y -> all.u4
  - r1.y -> all.u5
  - r2.y -> all.u6
  - r3.y -> all.u7
  - l_and.y -> all.u8
  - l_or.y -> all.u9
  - l_or2.y -> all.u10
  - l_nor.y -> all.u11
  - l_xor.y -> all.u12
  - l_not.y -> all.u13
  - all.y -> sink.u
log: [pos.y, vel.y, sink.y]
)yaml";

TEST(CompiledMath, SelectionsComparisonsAndLogicMatchTheInterpreter) {
  // min_max over one input's elements and over 3 inputs; relations of
  // compare_to_constant and relational_operator held in modes and read
  // from the inputs; the logical operators but NAND.
  for (const char* solver : kSolvers) {
    const CompiledComparison c = ExpectCompiledMatchesYaml(WithSolver(kLogic, solver), solver);
    // 21 outputs and 3 derivatives, every one compiled.
    EXPECT_EQ(c.interpreted_calls, 0) << solver;
    EXPECT_EQ(c.compiled_calls, 24) << solver;
  }
}

// == of compare_to_constant and relational_operator, and NAND, built in
// C++.
// Quantized levels of pos are equal over intervals of time.
void ExpectEqualityAndNand(const char* solver) {
  LoadedDiagram d = LoadDiagramFromString(WithSolver(
      "file_format: 1\nname: equality\nt_end: 6\nsolver: SOLVER\nblocks:\n  c: {type: constant, value: 1}\n",
      solver), solver, BuiltinBlockRegistry());
  DiagramBuilder b;
  b.AddBlock(std::make_unique<Constant>("drive", std::vector<double>{1.0}));
  b.AddBlock(std::make_unique<Sum>("acc", "+-", 1));
  b.AddBlock(std::make_unique<TransferFunction>("vel", std::vector<double>{1}, std::vector<double>{1, 0}));
  b.AddBlock(std::make_unique<TransferFunction>("pos", std::vector<double>{1}, std::vector<double>{1, 0}));
  b.AddBlock(std::make_unique<Quantizer>("fine", std::vector<double>{0.25}, 1));
  b.AddBlock(std::make_unique<Quantizer>("coarse", std::vector<double>{0.5}, 1));
  b.AddBlock(std::make_unique<CompareToConstant>("c_eq", Relation::kEq, std::vector<double>{0.5}, 1));
  b.AddBlock(std::make_unique<RelationalOperator>("r_eq", Relation::kEq, 1));
  b.AddBlock(std::make_unique<LogicalOperator>("nand", LogicalOperator::Operator::kNand, 2, 1));
  b.AddBlock(std::make_unique<Mux>("all", std::vector<int>{1, 1, 1}));
  b.AddBlock(std::make_unique<TransferFunction>("sink", std::vector<double>{1}, std::vector<double>{1, 0}, 3));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"drive.y", "acc.u0"}, {"pos.y", "acc.u1"}, {"acc.y", "vel.u"}, {"vel.y", "pos.u"},
           {"pos.y", "fine.u"}, {"pos.y", "coarse.u"}, {"fine.y", "c_eq.u"}, {"fine.y", "r_eq.u1"},
           {"coarse.y", "r_eq.u2"}, {"c_eq.y", "nand.u0"}, {"r_eq.y", "nand.u1"}, {"c_eq.y", "all.u0"},
           {"r_eq.y", "all.u1"}, {"nand.y", "all.u2"}, {"all.y", "sink.u"}})
    b.Connect(from, to);
  d.diagram = b.Build();
  d.log_signals = {{d.diagram->FindBlock("pos"), 0}, {d.diagram->FindBlock("sink"), 0}};
  const CompiledComparison c = ExpectCompiledMatches(d, solver);
  // acc, vel, pos, fine, coarse, c_eq, r_eq, nand, all; 3 derivatives.
  EXPECT_EQ(c.interpreted_calls, 0) << solver;
  EXPECT_EQ(c.compiled_calls, 12) << solver;
}

TEST(CompiledMath, EqualityAndNandMatchTheInterpreter) {
  for (const char* solver : kSolvers) ExpectEqualityAndNand(solver);
}

// The compiled form reads the parameters from the frame: diagrams that
// differ in their parameters' values only generate the same code.
TEST(CompiledMath, ParametersAreReadAtRunTimeNotWrittenIntoTheCode) {
  auto source = [](const std::string& yaml) {
    LoadedDiagram d = LoadDiagramFromString(yaml, "parameters", BuiltinBlockRegistry());
    return GenerateCode(*d.diagram, RhsSchedule(*d.diagram)).source;
  };
  std::string other = WithSolver(kArithmetic, kSolvers[0]);
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"k: [1, 4, 9]", "k: [2, 5, 7]"},
                                 {"k: 0.1,", "k: 0.3,"},
                                 {"k: [[1, 2, 0], [0, 1, -1]]", "k: [[3, 2, 1], [0, 4, -1]]"}}) {
    const size_t at = other.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    other.replace(at, from.size(), to);
  }
  EXPECT_EQ(source(WithSolver(kArithmetic, kSolvers[0])), source(other));
  std::string logic = WithSolver(kLogic, kSolvers[0]), changed = logic;
  const std::string from = "constant: 0.5", to = "constant: 0.75";
  changed.replace(changed.find(from), from.size(), to);
  EXPECT_EQ(source(logic), source(changed));
}

// The functions that check their domain compute it compiled inside it, and
// outside it fail where and as the interpreter fails: the same time, block
// and channel (ExpectCompiledMatches compares the errors' messages).
const char* const kDomains = R"yaml(file_format: 1
name: domains
t_end: 4
solver: SOLVER
blocks:
  one: {type: constant, value: 1}
  x:   {type: integrator, initial: 1}
  neg: {type: gain, k: -1}
  f:   {type: math, function: FUNCTION}
  v:   {type: constant, value: 0.5}
  y:   {type: integrator}
connections:
  - one.y -> neg.u
  - neg.y -> x.u
  - x.y -> f.u
  - f.y -> y.u
log: [x.y, f.y, y.y]
)yaml";

TEST(CompiledMath, FunctionsThatCheckTheirDomainFailAsTheInterpreterDoes) {
  // x = 1 - t leaves the domains of sqrt, log and log10 at t = 1, of asin
  // and acos at t = 2; the reciprocal fails only if a step lands on x = 0.
  for (const char* fn : {"sqrt", "log", "log10", "asin", "acos", "reciprocal"}) {
    for (const char* solver : kSolvers) {
      std::string yaml = WithSolver(kDomains, solver);
      yaml.replace(yaml.find("FUNCTION"), 8, fn);
      const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, std::string(fn) + " " + solver);
      EXPECT_EQ(c.interpreted_calls, 0) << fn;
      if (std::string(fn) != "reciprocal") EXPECT_FALSE(c.failure.empty()) << fn << " " << solver;
    }
  }
}

}  // namespace
}  // namespace blockflow::testing
