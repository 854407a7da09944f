// Outputs kept in local arrays of the generated code (InlineTable::
// KeepLocal, engine/codegen.cc): only those that compiled calls of the same
// part alone read; the others are written to the frame, where the
// interpreter reads them.
#include <string>

#include "blockflow/engine/codegen.h"
#include "blockflow/tests/compiled/compiled_test_util.h"

namespace blockflow::testing {
namespace {

TEST(CompiledLocals, AnOutputTheInterpreterReadsStaysInTheFrame) {
  // g.y is read by a lag (compiled) only: local. h.y is read by an fcn,
  // which has no compiled form and reads its input from the frame.
  const char* yaml = R"(
file_format: 1
name: locals
t_end: 1
solver: {type: ode4, h: 1e-3}
blocks:
  src: {type: sine, frequency: 1}
  g: {type: gain, k: 2}
  a: {type: transfer_function, num: [1], den: [0.5, 1]}
  h: {type: gain, k: 3}
  f: {type: fcn, expression: "u * 2"}
  b: {type: transfer_function, num: [1], den: [0.2, 1]}
connections: [src.y -> g.u, g.y -> a.u, src.y -> h.u, h.y -> f.u, f.y -> b.u]
log: [a.y, b.y]
)";
  LoadedDiagram d = LoadDiagramFromString(yaml, "locals.yaml", BuiltinBlockRegistry());
  const std::string source = GenerateCode(*d.diagram, RhsSchedule(*d.diagram)).source;
  const std::string g = std::to_string(d.diagram->OutputOffset({d.diagram->FindBlock("g"), 0}));
  const std::string h = std::to_string(d.diagram->OutputOffset({d.diagram->FindBlock("h"), 0}));
  EXPECT_NE(source.find("double L" + g + "[1];"), std::string::npos) << source;
  EXPECT_EQ(source.find("(Y + " + g + ")"), std::string::npos) << source;
  EXPECT_EQ(source.find("double L" + h + "["), std::string::npos) << source;
  EXPECT_NE(source.find("(Y + " + h + ")"), std::string::npos) << source;
  const CompiledComparison c = ExpectCompiledMatches(d, "locals");
  EXPECT_EQ(c.interpreted_calls, 1);  // f
}

TEST(CompiledLocals, OutputsAcrossPartsAreWrittenToTheFrame) {
  // 300 lags: the schedule is cut into parts of 128 calls, and an output
  // whose reader is in the next part goes through the frame.
  const std::string yaml = LagChainYaml("name: parts\nt_end: 0.5\nsolver: {type: ode4, h: 1e-3}\nlog_dt: 0.01\n",
                                        300, 0.001, "[tf_299.y, tf_63.y, tf_64.y, tf_127.y]");
  LoadedDiagram d = LoadDiagramFromString(yaml, "parts.yaml", BuiltinBlockRegistry());
  const std::string source = GenerateCode(*d.diagram, RhsSchedule(*d.diagram)).source;
  EXPECT_NE(source.find("part_2("), std::string::npos);
  EXPECT_NE(source.find("(Y + "), std::string::npos);  // the outputs read by the next part
  EXPECT_NE(source.find("double L"), std::string::npos);
  ExpectCompiledMatches(d, "parts");
}

}  // namespace
}  // namespace blockflow::testing
