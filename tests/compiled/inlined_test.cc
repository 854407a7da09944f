// Inlined parameters (docs/compiled.md#inlined-parameters): a compiled
// schedule holds as numbers the parameters no one changes, reads the
// tunable ones at run time, and is never used with values other than the
// ones it holds.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "blockflow/engine/codegen.h"
#include "blockflow/engine/compiled.h"
#include "blockflow/engine/context.h"
#include "blockflow/tests/compiled/compiled_test_util.h"

namespace blockflow::testing {
namespace {

// A gain feeding a chain of two lags; gain.k and the lags' coefficients
// are what the schedule reads.
const char* kDiagram = R"(
file_format: 1
name: inlined
t_end: 2
solver: {type: ode4, h: 1e-3}
blocks:
  src: {type: sine, frequency: 1}
  g: {type: gain, k: 3}
  a: {type: transfer_function, num: [1], den: [0.5, 1]}
  b: {type: transfer_function, num: [2], den: [0.2, 1]}
connections: [src.y -> g.u, g.y -> a.u, a.y -> b.u]
log: [b.y]
)";

LoadedDiagram Load(const LoadOptions& options = {}) {
  return LoadDiagramFromString(kDiagram, "inlined.yaml", BuiltinBlockRegistry(), options);
}

TEST(InlinedParameters, WhatNoOneSetsIsANumberOfTheSource) {
  LoadedDiagram d = Load();
  std::unique_ptr<Context> context = d.diagram->CreateContext();
  const int g = d.diagram->FindBlock("g"), b = d.diagram->FindBlock("b");
  const int k = d.diagram->block(g).FindParameter("k");
  const std::vector<ScheduledCall> rhs = RhsSchedule(*d.diagram);

  const GeneratedCode all = GenerateCode(*d.diagram, rhs, context.get());
  const std::string k_offset = std::to_string(d.diagram->ParameterOffset(g, k));
  const std::string b_constants = std::to_string(d.diagram->layout(b).k_offset);
  EXPECT_NE(all.source.find("static constexpr double P_" + k_offset + "[1] = {(0x1.8p+1)};"), std::string::npos)
      << all.source;
  EXPECT_EQ(all.source.find("(P + " + k_offset + ")"), std::string::npos);
  EXPECT_EQ(all.source.find("(K + " + b_constants + ")"), std::string::npos);
  const int src_parameters = d.diagram->block(d.diagram->FindBlock("src")).num_parameters();
  EXPECT_EQ(all.inlined.parameters, src_parameters + 1);  // and g.k (the lags read run constants only)
  EXPECT_EQ(all.inlined.runtime_parameters, 0);
  EXPECT_TRUE(all.inlined.Matches(*context));

  // Set, g.k is read from the frame; a lag's coefficients are inlined
  // until one of its own parameters is set.
  context->SetParameter(g, k, std::vector<double>{3.0});
  context->DeclareTunable(b, d.diagram->block(b).FindParameter("den"));
  const GeneratedCode some = GenerateCode(*d.diagram, rhs, context.get());
  EXPECT_NE(some.source.find("(P + " + k_offset + ")"), std::string::npos);
  EXPECT_NE(some.source.find("(K + " + b_constants + ")"), std::string::npos);
  EXPECT_NE(some.source.find("K_" + std::to_string(d.diagram->layout(d.diagram->FindBlock("a")).k_offset)),
            std::string::npos);
  EXPECT_EQ(some.inlined.parameters, src_parameters);
  EXPECT_EQ(some.inlined.runtime_parameters, 1);

  // Without a context, nothing is inlined.
  const GeneratedCode none = GenerateCode(*d.diagram, rhs);
  EXPECT_TRUE(none.inlined.ranges.empty());
  EXPECT_EQ(none.source.find("static constexpr double"), std::string::npos);
}

TEST(InlinedParameters, ValuesMatchBitForBit) {
  // The code inlines g.k = 0; a context matches it while its g.k is 0,
  // not -0 or anything else.
  std::string yaml = kDiagram;
  yaml.replace(yaml.find("k: 3"), 4, "k: 0");
  LoadedDiagram d = LoadDiagramFromString(yaml, "inlined.yaml", BuiltinBlockRegistry());
  const GeneratedCode code = GenerateCode(*d.diagram, RhsSchedule(*d.diagram), d.diagram->CreateContext().get());
  std::unique_ptr<Context> context = d.diagram->CreateContext();
  EXPECT_TRUE(code.inlined.Matches(*context));
  const int g = d.diagram->FindBlock("g");
  const int k = d.diagram->block(g).FindParameter("k");
  context->SetParameter(g, k, std::vector<double>{-0.0});
  EXPECT_FALSE(code.inlined.Matches(*context));
  context->SetParameter(g, k, std::vector<double>{1e-300});
  EXPECT_FALSE(code.inlined.Matches(*context));
  context->SetParameter(g, k, std::vector<double>{0.0});
  EXPECT_TRUE(code.inlined.Matches(*context));
}

// A compiled run's log, and the key of the library it ran.
std::vector<double> RunLog(Simulator& sim, const LoadedDiagram& d, std::string* key = nullptr) {
  MemorySink sink;
  sim.SetLog(d.log_signals, &sink);
  sim.Run();
  if (key) *key = sim.compiled() ? sim.compiled()->key : "";
  return sink.values();
}

TEST(InlinedParameters, AParameterChangedBetweenRunsIsNeverIgnored) {
  LoadedDiagram d = Load();
  const int a = d.diagram->FindBlock("a");
  const int den = d.diagram->block(a).FindParameter("den");
  SimulationOptions options = d.options;
  options.compiled = true;
  Simulator compiled(*d.diagram, options);
  Simulator interpreted(*d.diagram, d.options);
  std::string first, second, third;
  EXPECT_EQ(RunLog(compiled, d, &first), RunLog(interpreted, d));
  ASSERT_FALSE(first.empty());
  EXPECT_FALSE(compiled.compiled()->inlined.ranges.empty());

  // a's den changes between runs: the next run compiles a library that
  // reads it, and logs what the interpreter logs with it.
  for (Simulator* sim : {&compiled, &interpreted}) sim->context().SetParameter(a, den, std::vector<double>{2.0, 1.0});
  const std::vector<double> changed = RunLog(compiled, d, &second);
  EXPECT_EQ(changed, RunLog(interpreted, d));
  EXPECT_NE(second, first);
  // And again: no new library, the value is read at run time.
  for (Simulator* sim : {&compiled, &interpreted}) sim->context().SetParameter(a, den, std::vector<double>{0.1, 1.0});
  const std::vector<double> again = RunLog(compiled, d, &third);
  EXPECT_EQ(again, RunLog(interpreted, d));
  EXPECT_EQ(third, second);
  EXPECT_NE(again, changed);
}

TEST(InlinedParameters, ALibraryGivenThatInlinesAChangedValueIsRefused) {
  LoadedDiagram d = Load();
  const int g = d.diagram->FindBlock("g");
  std::unique_ptr<Context> values = d.diagram->CreateContext();
  std::shared_ptr<const CompiledDiagram> lib = GetCompiledDiagram(*d.diagram, CompilerSettings::Default(), values.get());
  ASSERT_NE(lib, nullptr);
  Simulator sim(*d.diagram, d.options);
  sim.UseCompiled(lib);
  MemorySink sink;
  sim.SetLog(d.log_signals, &sink);
  sim.Run();  // the values it holds
  EXPECT_EQ(sim.compiled(), lib.get());
  sim.context().SetParameter(g, d.diagram->block(g).FindParameter("k"), std::vector<double>{4.0});
  EXPECT_THROW(sim.Run(), std::invalid_argument);
}

TEST(InlinedParameters, WhatSetNamesIsTunable) {
  // A block's own parameter, and one computed from a diagram parameter.
  const char* yaml = R"(
file_format: 1
name: set
t_end: 1
parameters: {tau: 0.2}
blocks:
  src: {type: sine, frequency: 1}
  g: {type: gain, k: 3}
  a: {type: transfer_function, num: [1], den: [0.5, 1]}
  b: {type: transfer_function, num: [2], den: "= [tau, 1]"}
connections: [src.y -> g.u, g.y -> a.u, a.y -> b.u]
log: [b.y]
)";
  LoadOptions options;
  options.sets = {"g.k=5", "tau=0.3"};
  LoadedDiagram d = LoadDiagramFromString(yaml, "set.yaml", BuiltinBlockRegistry(), options);
  using P = std::pair<std::string, std::string>;
  EXPECT_EQ(d.options.tunable_parameters, (std::vector<P>{{"b", "den"}, {"g", "k"}}));
  Simulator sim(*d.diagram, d.options);
  const int g = d.diagram->FindBlock("g"), a = d.diagram->FindBlock("a"), b = d.diagram->FindBlock("b");
  EXPECT_TRUE(sim.context().parameter_tunable(g, d.diagram->block(g).FindParameter("k")));
  EXPECT_TRUE(sim.context().parameter_tunable(b, d.diagram->block(b).FindParameter("den")));
  EXPECT_FALSE(sim.context().parameter_tunable(a, d.diagram->block(a).FindParameter("den")));
  EXPECT_FALSE(sim.context().parameter_tunable(b, d.diagram->block(b).FindParameter("num")));
  // Without --set, nothing is.
  EXPECT_TRUE(LoadDiagramFromString(yaml, "set.yaml", BuiltinBlockRegistry()).options.tunable_parameters.empty());
}

TEST(InlinedParameters, TheDiagramRunsTheSameEveryWay) {
  const CompiledComparison c = ExpectCompiledMatches(Load(), "inlined");
  EXPECT_EQ(c.interpreted_calls, 0);
}

}  // namespace
}  // namespace blockflow::testing
