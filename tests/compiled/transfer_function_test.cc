// transfer_function compiled (blocks/kernels/transfer_function.h).
#include "blockflow/tests/compiled/compiled_test_util.h"

namespace blockflow::testing {
namespace {

TEST(CompiledTransferFunction, LagsOfEveryShapeMatchTheInterpreter) {
  // Orders 1 to 3, a proper one with feedthrough, two channels, a leading
  // zero of num, a den[0] other than 1, under RK4 and under CVODE.
  for (const char* solver : {"{type: ode4, h: 1e-3}", "{type: cvode}"}) {
    const std::string yaml = std::string(
        "file_format: 1\nname: tf\nt_end: 2\nsolver: ") + solver + "\n"
        "blocks:\n"
        "  src: {type: sine, width: 2, amplitude: [1, 2], frequency: [1, 3]}\n"
        "  a: {type: transfer_function, num: [1], den: [0.5, 1]}\n"
        "  b: {type: transfer_function, num: [0, 2, 1], den: [1, 3, 1]}\n"
        "  c: {type: transfer_function, num: [1, 0.3, 2, 1], den: [2, 1, 3, 1]}\n"
        "connections:\n  - src.y -> a.u\n  - a.y -> b.u\n  - b.y -> c.u\n"
        "log: [a.y, b.y, c.y]\n";
    const CompiledComparison c = ExpectCompiledMatchesYaml(yaml, solver);
    // src.y, a.y, b.y and the three lags' derivatives (c.y feeds no
    // derivative: it is computed at major steps only); the five of the
    // lags are compiled.
    EXPECT_EQ(c.compiled_calls + c.interpreted_calls, 6);
    EXPECT_GE(c.compiled_calls, 5);
  }
}

}  // namespace
}  // namespace blockflow::testing
