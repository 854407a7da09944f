// The YAML loader and the builder's checks: every error kind, cited at its
// file:line:column, and the conventions of docs/format.md that must load.
#include "blockflow/engine/load/loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/context.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

class LoaderTest : public ::testing::Test {
 protected:
  LoadedDiagram Load(const std::string& yaml, const LoadOptions& options = {}) {
    return LoadDiagramFromString(yaml, "test.yaml", registry_, options);
  }
  // The error a diagram must produce.
  InputError Error(const std::string& yaml, const LoadOptions& options = {}) {
    try {
      Load(yaml, options);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "the diagram loaded without error:\n" << yaml;
    return InputError({});
  }
  // Finds a diagnostic of `kind`; fails the test when there is none.
  static const Diagnostic* Find(const InputError& e, ErrorKind kind) {
    for (const Diagnostic& d : e.diagnostics())
      if (d.kind == kind) return &d;
    ADD_FAILURE() << "no " << ErrorKindName(kind) << " in:\n" << e.what();
    return nullptr;
  }
  static void ExpectAt(const InputError& e, ErrorKind kind, int line, int column) {
    const Diagnostic* d = Find(e, kind);
    if (!d) return;
    EXPECT_EQ(d->loc.line, line) << d->message;
    EXPECT_EQ(d->loc.column, column) << d->message;
  }
  double Parameter(const LoadedDiagram& d, const std::string& block, const std::string& name,
                   int index = 0) {
    int b = d.diagram->FindBlock(block);
    EXPECT_GE(b, 0);
    int p = d.diagram->block(b).FindParameter(name);
    EXPECT_GE(p, 0);
    return d.diagram->block(b).parameter(p).value.at(index);
  }

  BlockRegistry registry_ = BuiltinBlockRegistry();
};

TEST_F(LoaderTest, YamlSyntaxErrorCitesItsPlace) {
  InputError e = Error("file_format: 1\nblocks:\n  a: {type: gain, k: [1, 2}\n");
  const Diagnostic* d = Find(e, ErrorKind::kYamlSyntax);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->loc.line, 3);
  EXPECT_EQ(d->loc.file, "test.yaml");
}

TEST_F(LoaderTest, EmptyTextIsAnError) {
  EXPECT_TRUE(Error("").Has(ErrorKind::kEmptyFile));
  EXPECT_TRUE(Error("# only a comment\n").Has(ErrorKind::kEmptyFile));
}

TEST_F(LoaderTest, FileFormatMustBeOne) {
  ExpectAt(Error("file_format: 2\nblocks: {}\n"), ErrorKind::kFileFormat, 1, 14);
  EXPECT_TRUE(Error("blocks: {}\n").Has(ErrorKind::kFileFormat));
}

TEST_F(LoaderTest, UnknownTopLevelKeySuggestsTheClosest) {
  InputError e = Error("file_format: 1\nconections: []\n");
  ExpectAt(e, ErrorKind::kUnknownKey, 2, 1);
  EXPECT_NE(Find(e, ErrorKind::kUnknownKey)->message.find("did you mean 'connections'"),
            std::string::npos);
}

TEST_F(LoaderTest, UnknownBlockTypeListsTheKnownOnes) {
  InputError e = Error("file_format: 1\nblocks:\n  a: {type: gian}\n");
  ExpectAt(e, ErrorKind::kUnknownBlockType, 3, 13);
  const std::string& m = Find(e, ErrorKind::kUnknownBlockType)->message;
  EXPECT_NE(m.find("did you mean 'gain'"), std::string::npos) << m;
  EXPECT_NE(m.find("integrator"), std::string::npos) << m;
}

TEST_F(LoaderTest, UnknownParameterSuggestsTheClosest) {
  InputError e = Error("file_format: 1\nblocks:\n  s: {type: step, finall: 1}\n");
  ExpectAt(e, ErrorKind::kUnknownParameter, 3, 19);
  EXPECT_NE(Find(e, ErrorKind::kUnknownParameter)->message.find("did you mean 'final'"),
            std::string::npos);
}

TEST_F(LoaderTest, MissingRequiredParameterCitesTheBlock) {
  ExpectAt(Error("file_format: 1\nblocks:\n  h: {type: zoh}\n  c: {type: constant}\n"
                 "connections: [c.y -> h.u]\n"),
           ErrorKind::kMissingParameter, 3, 3);
}

TEST_F(LoaderTest, OutOfRangeNanAndInfinityAreRefused) {
  const std::string head = "file_format: 1\nblocks:\n  c: {type: constant}\n  h: {type: zoh, sample_time: ";
  const std::string tail = "}\nconnections: [c.y -> h.u]\n";
  EXPECT_TRUE(Error(head + "0" + tail).Has(ErrorKind::kSampleTime));
  EXPECT_TRUE(Error(head + "-0.02" + tail).Has(ErrorKind::kSampleTime));
  EXPECT_TRUE(Error(head + ".nan" + tail).Has(ErrorKind::kSampleTime));
  InputError e = Error("file_format: 1\nblocks:\n  s: {type: step, final: .inf}\n");
  ExpectAt(e, ErrorKind::kOutOfRange, 3, 26);
}

TEST_F(LoaderTest, UnitsConvertToSi) {
  LoadedDiagram d = Load(
      "file_format: 1\nblocks:\n"
      "  s: {type: step, time: \"20 ms\", final: [\"57 deg\", \"-86 deg\", 2]}\n"
      "  h: {type: zoh, sample_time: \"20 ms\"}\n"
      "connections: [s.y -> h.u]\n");
  EXPECT_DOUBLE_EQ(Parameter(d, "s", "final", 0), 57.0 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(Parameter(d, "s", "final", 1), -86.0 * std::numbers::pi / 180.0);
  EXPECT_EQ(Parameter(d, "s", "final", 2), 2.0);
  EXPECT_DOUBLE_EQ(Parameter(d, "s", "time", 0), 0.02);
  EXPECT_EQ(d.diagram->block(d.diagram->FindBlock("s")).output(0).width, 3);
  ASSERT_EQ(d.diagram->rates().size(), 1u);
  EXPECT_DOUBLE_EQ(d.diagram->rates()[0].period, 0.02);
}

TEST_F(LoaderTest, WrongUnitIsAnError) {
  InputError e = Error("file_format: 1\nblocks:\n  s: {type: step, time: \"3 deg\"}\n");
  ExpectAt(e, ErrorKind::kBadUnit, 3, 25);
  EXPECT_TRUE(Error("file_format: 1\nblocks:\n  s: {type: step, time: \"3 furlong\"}\n")
                  .Has(ErrorKind::kBadUnit));
}

TEST_F(LoaderTest, ExpressionsUseDiagramParametersElementwise) {
  LoadedDiagram d = Load(
      "file_format: 1\n"
      "parameters:\n  Ixx: 0.094\n  Izz: 0.086\n  b: \"= [1/Ixx, 1/Ixx, 1/Izz]\"\n  m: 1.923\n  g: 9.8\n"
      "blocks:\n"
      "  c: {type: constant, value: \"= m * g\"}\n"
      "  k: {type: gain, k: \"= 2*b\"}\n"
      "  s: {type: step, final: \"= b\"}\n"
      "connections: [s.y -> k.u]\n");
  EXPECT_DOUBLE_EQ(Parameter(d, "c", "value"), 1.923 * 9.8);
  EXPECT_DOUBLE_EQ(Parameter(d, "k", "k", 2), 2.0 / 0.086);
  EXPECT_DOUBLE_EQ(Parameter(d, "s", "final", 0), 1.0 / 0.094);
}

TEST_F(LoaderTest, ExpressionWithUnknownNameSuggestsTheClosest) {
  InputError e = Error(
      "file_format: 1\nparameters: {Ixx: 1}\nblocks:\n  c: {type: constant, value: \"= 1/Ixy\"}\n");
  ExpectAt(e, ErrorKind::kBadExpression, 4, 30);
  EXPECT_NE(Find(e, ErrorKind::kBadExpression)->message.find("did you mean 'Ixx'"),
            std::string::npos);
}

TEST_F(LoaderTest, RaggedAndNonNumericMatricesAreRefused) {
  ExpectAt(Error("file_format: 1\nblocks:\n  k: {type: gain, k: [[1, 2], [3]]}\n"),
           ErrorKind::kRaggedMatrix, 3, 31);
  ExpectAt(Error("file_format: 1\nblocks:\n  k: {type: gain, k: [[1, x], [3, 4]]}\n"),
           ErrorKind::kBadValue, 3, 27);
}

TEST_F(LoaderTest, DuplicateBlockIdIsAnError) {
  ExpectAt(Error("file_format: 1\nblocks:\n  a: {type: constant}\n  a: {type: constant}\n"),
           ErrorKind::kDuplicateId, 4, 3);
}

TEST_F(LoaderTest, UnknownPortSuggestsTheClosest) {
  InputError e = Error("file_format: 1\nblocks:\n  c: {type: constant}\n  k: {type: gain}\n"
                       "connections:\n  - c.y -> k.uu\n");
  ExpectAt(e, ErrorKind::kUnknownPort, 6, 5);
  EXPECT_NE(Find(e, ErrorKind::kUnknownPort)->message.find("did you mean 'u'"), std::string::npos);
}

TEST_F(LoaderTest, UnknownBlockInConnection) {
  ExpectAt(Error("file_format: 1\nblocks:\n  c: {type: constant}\nconnections:\n  - c.y -> kk.u\n"),
           ErrorKind::kUnknownBlock, 5, 5);
}

TEST_F(LoaderTest, WidthMismatchCitesTheConnection) {
  ExpectAt(Error("file_format: 1\nblocks:\n  c: {type: constant, value: [1, 2]}\n"
                 "  k: {type: gain, width: 3}\nconnections:\n  - c.y -> k.u\n"),
           ErrorKind::kWidthMismatch, 6, 5);
}

TEST_F(LoaderTest, InputDrivenTwiceAndInputNotDriven) {
  InputError e = Error(
      "file_format: 1\nblocks:\n  a: {type: constant}\n  b: {type: constant}\n"
      "  s: {type: sum, signs: \"+-\"}\n"
      "connections:\n  - a.y -> s.u0\n  - b.y -> s.u0\n");
  ExpectAt(e, ErrorKind::kDrivenTwice, 8, 5);
  ExpectAt(e, ErrorKind::kNotDriven, 5, 3);
  EXPECT_NE(Find(e, ErrorKind::kNotDriven)->message.find("s.u1"), std::string::npos);
}

TEST_F(LoaderTest, AlgebraicLoopNamesEveryBlockInTheCycle) {
  InputError e = Error(
      "file_format: 1\nblocks:\n  r: {type: constant}\n  e: {type: sum, signs: \"+-\"}\n"
      "  k: {type: gain, k: 2}\n  m: {type: gain, k: 0.5}\n"
      "connections:\n  - r.y -> e.u0\n  - e.y -> k.u\n  - k.y -> m.u\n  - m.y -> e.u1\n");
  const Diagnostic* d = Find(e, ErrorKind::kAlgebraicLoop);
  ASSERT_TRUE(d);
  for (const char* b : {"'e'", "e.y", "k.y", "m.y"})
    EXPECT_NE(d->message.find(b == std::string("'e'") ? "e, k, m" : b), std::string::npos)
        << d->message;
  EXPECT_EQ(d->loc.line, 4);
}

TEST_F(LoaderTest, IntegratorBreaksTheLoop) {
  LoadedDiagram d = Load(
      "file_format: 1\nblocks:\n  r: {type: constant}\n  e: {type: sum, signs: \"+-\"}\n"
      "  k: {type: gain, k: 2}\n  x: {type: integrator}\n"
      "connections:\n  - r.y -> e.u0\n  - e.y -> k.u\n  - k.y -> x.u\n  - x.y -> e.u1\n");
  EXPECT_EQ(d.diagram->num_continuous_states(), 1);
  // The integrator's output comes before the sum that reads it.
  const auto& order = d.diagram->sorted_outputs();
  auto pos = [&](const std::string& name) {
    int b = d.diagram->FindBlock(name);
    return std::find_if(order.begin(), order.end(), [&](const PortRef& p) { return p.block == b; }) -
           order.begin();
  };
  EXPECT_LT(pos("x"), pos("e"));
  EXPECT_LT(pos("e"), pos("k"));
}

TEST_F(LoaderTest, ThreeMistakesAreAllReportedWithTheirLines) {
  InputError e = Error(
      "file_format: 1\n"
      "blocks:\n"
      "  src:  {type: stp, final: 1}\n"      // unknown type, line 3
      "  k:    {type: gain, kk: 2}\n"        // unknown parameter, line 4
      "  int1: {type: integrator}\n"
      "  c:    {type: constant}\n"
      "connections:\n"
      "  - c.y -> int1.x\n");                // unknown port, line 8
  ASSERT_EQ(e.diagnostics().size(), 3u) << e.what();
  ExpectAt(e, ErrorKind::kUnknownBlockType, 3, 16);
  ExpectAt(e, ErrorKind::kUnknownParameter, 4, 22);
  ExpectAt(e, ErrorKind::kUnknownPort, 8, 5);
  const std::string report = e.what();
  EXPECT_NE(report.find("test.yaml:3:16"), std::string::npos) << report;
  EXPECT_NE(report.find("test.yaml:4:22"), std::string::npos) << report;
  EXPECT_NE(report.find("test.yaml:8:5"), std::string::npos) << report;
}

TEST_F(LoaderTest, TEndMustBePositive) {
  ExpectAt(Error("file_format: 1\nt_end: 0\nblocks: {}\n"), ErrorKind::kOutOfRange, 2, 8);
  ExpectAt(Error("file_format: 1\nt_end: -5\nblocks: {}\n"), ErrorKind::kOutOfRange, 2, 8);
}

TEST_F(LoaderTest, SolverSectionIsReadAndChecked) {
  LoadedDiagram d = Load(
      "file_format: 1\nsolver: {type: cvode, method: adams, rtol: 1e-9, atol: 1e-11, max_step: "
      "\"5 ms\"}\nblocks: {}\n");
  EXPECT_EQ(d.options.solver.method, SolverConfig::Method::kAdams);
  EXPECT_EQ(d.options.solver.rtol, 1e-9);
  EXPECT_DOUBLE_EQ(d.options.solver.max_step, 0.005);
  LoadedDiagram r = Load("file_format: 1\nsolver: {type: ode4, h: 0.001}\nblocks: {}\n");
  EXPECT_EQ(r.options.solver.type, SolverConfig::Type::kOde4);
  EXPECT_TRUE(Error("file_format: 1\nsolver: {type: euler}\nblocks: {}\n").Has(ErrorKind::kBadValue));
  ExpectAt(Error("file_format: 1\nsolver: {rtoll: 1}\nblocks: {}\n"), ErrorKind::kUnknownKey, 2, 10);
  EXPECT_TRUE(Error("file_format: 1\nsolver: {rtol: -1}\nblocks: {}\n").Has(ErrorKind::kOutOfRange));
}

TEST_F(LoaderTest, LogSignalsAreResolvedAndChecked) {
  const std::string body = "file_format: 1\nblocks:\n  s: {type: step}\n";
  LoadedDiagram d = Load(body + "log: [s.y, s.ydot]\n");
  ASSERT_EQ(d.log_signals.size(), 2u);
  EXPECT_EQ(d.log_signals[1].port, 1);
  LoadedDiagram m = Load(body + "log: {signals: [s.y], log_dt: 0.1}\n");
  EXPECT_EQ(m.options.log_dt, 0.1);
  ExpectAt(Error(body + "log: [s.yy]\n"), ErrorKind::kUnknownPort, 4, 7);
}

TEST_F(LoaderTest, LogLabelsNameEachChannelOfALoggedSignal) {
  const std::string body =
      "file_format: 1\nblocks:\n  c: {type: constant, value: [1, 2, 3]}\n  s: {type: step}\n"
      "connections: []\n";
  LoadedDiagram d = Load(body + "log:\n  signals: [c.y, s.y]\n  labels: {c.y: [roll, pitch, yaw], s.y: ref}\n");
  const std::map<std::string, std::string> expected{
      {"c.y[0]", "roll"}, {"c.y[1]", "pitch"}, {"c.y[2]", "yaw"}, {"s.y[0]", "ref"}};
  EXPECT_EQ(d.column_labels, expected);
  // One name per channel, of a signal that is logged, in printable text
  // without the separators of the CSV's labels line.
  ExpectAt(Error(body + "log:\n  signals: [c.y]\n  labels: {c.y: [roll, pitch]}\n"),
           ErrorKind::kWidthMismatch, 8, 12);
  ExpectAt(Error(body + "log:\n  signals: [c.y]\n  labels: {s.y: [ref]}\n"), ErrorKind::kUnknownPort, 8, 12);
  ExpectAt(Error(body + "log:\n  signals: [c.y]\n  labels: {c.y: [roll, \"a=b\", yaw]}\n"),
           ErrorKind::kBadValue, 8, 24);
  ExpectAt(Error(body + "log:\n  signals: [c.y]\n  labels: [roll]\n"), ErrorKind::kBadValue, 8, 11);
  // --log names other signals: the labels of the diagram's are dropped.
  LoadOptions o;
  o.log = {"s.y"};
  EXPECT_EQ(Load(body + "log:\n  signals: [c.y]\n  labels: {c.y: [roll, pitch, yaw]}\n", o).column_labels.size(),
            0u);
}

TEST_F(LoaderTest, SetOverridesABlockParameterOrADiagramParameter) {
  const std::string yaml =
      "file_format: 1\nparameters: {kp: 2}\nblocks:\n  k: {type: gain, k: \"= kp\"}\n"
      "  c: {type: constant}\nconnections: [c.y -> k.u]\n";
  LoadOptions o;
  o.sets = {"kp=5"};
  EXPECT_EQ(Parameter(Load(yaml, o), "k", "k"), 5.0);
  o.sets = {"k.k=[7]"};
  EXPECT_EQ(Parameter(Load(yaml, o), "k", "k"), 7.0);
  o.sets = {"kk.k=1"};
  EXPECT_TRUE(Error(yaml, o).Has(ErrorKind::kBadOverride));
  o.sets = {"k.kq=1"};
  EXPECT_TRUE(Error(yaml, o).Has(ErrorKind::kUnknownParameter));
}

TEST_F(LoaderTest, ASetValueIsOneYamlDocumentAndNeverHangsTheParser) {
  const std::string yaml =
      "file_format: 1\nparameters: {kp: 2}\nblocks:\n  k: {type: gain, k: \"= kp\"}\n"
      "  c: {type: constant}\nconnections: [c.y -> k.u]\n";
  LoadOptions o;
  // yaml-cpp 0.7's LoadAll never returned on a ',' where a value starts.
  for (const char* bad : {"kp=,", "kp=1\n---\n2", "kp=[1"}) {
    o.sets = {bad};
    InputError e = Error(yaml, o);
    EXPECT_TRUE(e.Has(ErrorKind::kBadOverride)) << e.what();
    EXPECT_NE(std::string(e.what()).find("the value is not YAML"), std::string::npos) << e.what();
  }
  o.sets = {"kp=1\n---\n2"};
  EXPECT_NE(std::string(Error(yaml, o).what()).find("a second YAML document in the value"),
            std::string::npos);
}

TEST_F(LoaderTest, OverridesDoNotChangeAnAliasOfTheValue) {
  // kd is written as an alias of kp's value; overriding kp leaves kd alone.
  const std::string yaml =
      "file_format: 1\nparameters:\n  kp: &gain 0.8\n  kd: *gain\n"
      "blocks:\n  p: {type: gain, k: \"= kp\"}\n  d: {type: gain, k: \"= kd\"}\n"
      "  c: {type: constant}\nconnections: [c.y -> p.u, c.y -> d.u]\n";
  LoadOptions o;
  o.sets = {"kp=2"};
  LoadedDiagram d = Load(yaml, o);
  EXPECT_EQ(Parameter(d, "p", "k"), 2.0);
  EXPECT_EQ(Parameter(d, "d", "k"), 0.8);
}

TEST_F(LoaderTest, AFailedIncludeIsReportedOnce) {
  // Not again as "no block named 'law'" at each of its connections.
  InputError e = Error(
      "file_format: 1\nblocks:\n  c: {type: constant}\n"
      "  law: {type: subsystem, file: no_such_law.yaml}\n  k: {type: gain}\n"
      "connections:\n  - c.y -> law.e\n  - law.u -> k.u\n");
  ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
  ExpectAt(e, ErrorKind::kIncludeMissing, 4, 32);
}

TEST_F(LoaderTest, AMiswiredInputIsNotAlsoReportedUnconnected) {
  InputError e = Error(
      "file_format: 1\nblocks:\n  c: {type: constant, value: [1, 2]}\n  k: {type: gain, width: 3}\n"
      "  x: {type: integrator}\n  h: {type: zoh, sample_time: 0.1}\n"
      "connections:\n  - c.y -> k.u\n  - x.yy -> h.u\n  - h.y -> x.u\n");
  ExpectAt(e, ErrorKind::kWidthMismatch, 8, 5);
  ExpectAt(e, ErrorKind::kUnknownPort, 9, 5);
  EXPECT_FALSE(e.Has(ErrorKind::kNotDriven)) << e.what();
}

TEST_F(LoaderTest, DeepNestingIsASyntaxErrorAtTheInnermostList) {
  // yaml-cpp's depth guard stops the parser; the error cites the innermost
  // list opened before it, on line 2, not the end of the text.
  const int depth = 10000;
  InputError e = Error("file_format: 1\nblocks: " + std::string(depth, '[') + std::string(depth, ']') + "\n");
  const Diagnostic* d = Find(e, ErrorKind::kYamlSyntax);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->loc.line, 2);
  EXPECT_GT(d->loc.column, 9);
  EXPECT_LT(d->loc.column, depth);
  EXPECT_NE(d->message.find("nested"), std::string::npos) << d->message;
}

TEST_F(LoaderTest, LogSignalsMustBeAList) {
  ExpectAt(Error("file_format: 1\nblocks:\n  s: {type: step}\nlog: {signals: {s: y}}\n"),
           ErrorKind::kBadValue, 4, 16);
}

TEST_F(LoaderTest, ATooLargeFileIsRefusedAtItsFirstLine) {
  LoadOptions o;
  o.max_file_bytes = 100;
  const std::string path = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/mixed_rate_servo.yaml";
  try {
    LoadDiagram(path, registry_, o);
    ADD_FAILURE() << "a file larger than max_file_bytes loaded";
  } catch (const InputError& e) {
    ExpectAt(e, ErrorKind::kFileTooLarge, 1, 1);
  }
}

TEST_F(LoaderTest, ContextParametersMayBeOverriddenPerRun) {
  LoadedDiagram d = Load("file_format: 1\nblocks:\n  k: {type: gain, k: [1, 2, 3]}\n"
                         "  c: {type: constant, value: [1, 1, 1]}\nconnections: [c.y -> k.u]\n");
  auto ctx = d.diagram->CreateContext();
  int k = d.diagram->FindBlock("k");
  ctx->SetParameterElement(k, 0, 1, 20.0);
  EXPECT_EQ(ctx->parameter(k, 0)[1], 20.0);
  EXPECT_EQ(d.diagram->block(k).parameter(0).value[1], 2.0);  // the diagram is untouched
  EXPECT_THROW(ctx->SetParameter(k, 0, std::vector<double>{1, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace blockflow

namespace blockflow {
namespace {

// A choice written as itself is the choice, even when it reads as
// something else: "==" as an expression, NAND as NaN in a unit D.
TEST(LoaderChoicesTest, ChoicesThatLookLikeExpressionsOrQuantitiesAreTheirText) {
  LoadedDiagram d = LoadDiagramFromString(
      "file_format: 1\n"
      "t_end: 1\n"
      "blocks:\n"
      "  a: {type: constant, value: 1}\n"
      "  b: {type: constant, value: 0}\n"
      "  eq: {type: relational_operator, operator: ==}\n"
      "  eq2: {type: compare_to_constant, operator: \"==\", constant: 1}\n"
      "  nand: {type: logical_operator, operator: NAND, inputs: 2}\n"
      "connections:\n"
      "  - a.y -> eq.u1\n  - b.y -> eq.u2\n  - a.y -> eq2.u\n"
      "  - a.y -> nand.u0\n  - a.y -> nand.u1\n"
      "log: [eq.y, eq2.y, nand.y]\n",
      "choices.yaml", BuiltinBlockRegistry());
  MemorySink sink;
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &sink);
  sim.Run();
  EXPECT_EQ(sink.value(0, 0), 0.0);  // 1 == 0
  EXPECT_EQ(sink.value(0, 1), 1.0);  // 1 == 1
  EXPECT_EQ(sink.value(0, 2), 0.0);  // NAND(1, 1)
  // A word that is no choice is still refused, with the choices.
  try {
    LoadDiagramFromString("file_format: 1\nblocks:\n  n: {type: logical_operator, operator: NANDD}\n", "bad.yaml",
                          BuiltinBlockRegistry());
    ADD_FAILURE() << "NANDD loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected one of"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace blockflow
