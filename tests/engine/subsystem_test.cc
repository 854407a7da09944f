// Subsystems: a channel written once and used three times gives the same
// run as the diagram written out flat, and the include checks hold.
#include <gtest/gtest.h>

#include <cmath>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

const std::string kDir = std::string(BLOCKFLOW_TEST_DATA) + "/subsystem/";

MemorySink RunFile(const std::string& file) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagram(file, registry);
  MemorySink sink;
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &sink);
  sim.Run();
  return sink;
}

InputError LoadError(const std::string& yaml) {
  BlockRegistry registry = BuiltinBlockRegistry();
  try {
    LoadDiagramFromString(yaml, kDir + "parent.yaml", registry);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "loaded without error";
  return InputError({});
}

TEST(SubsystemTest, ThreeInstancesEqualTheFlatDiagramBitForBit) {
  MemorySink nested = RunFile(kDir + "three_channels.yaml");
  MemorySink flat = RunFile(kDir + "three_channels_flat.yaml");
  ASSERT_EQ(nested.num_rows(), flat.num_rows());
  ASSERT_EQ(nested.columns().size(), flat.columns().size());
  ASSERT_EQ(nested.num_rows(), 101u);
  for (size_t r = 0; r < nested.num_rows(); ++r) {
    EXPECT_EQ(nested.times()[r], flat.times()[r]);
    for (size_t c = 0; c < nested.columns().size(); ++c)
      ASSERT_EQ(nested.value(r, c), flat.value(r, c)) << "row " << r << " column " << c;
  }
  EXPECT_EQ(nested.columns()[0], "roll/plant.y[0]");
}

// Each instance got its own parameters: every channel matches the exact
// ZOH recursion of x' = -a x + u under u[k] = k (r[k] - x[k]).
TEST(SubsystemTest, EachInstanceRunsWithItsOwnParameters) {
  MemorySink s = RunFile(kDir + "three_channels.yaml");
  struct Channel { double k, a, r; int column; };
  const Channel channels[] = {{2, 1, 1.0, 0}, {3, 2, -1.0, 1}, {1, 1, 0.5, 2}};
  const double T = 0.02;
  for (const Channel& ch : channels) {
    const double phi = std::exp(-ch.a * T), gamma = (1 - phi) / ch.a;
    double x = 0.0;
    for (size_t row = 0; row < s.num_rows(); ++row) {
      const double t = s.times()[row];
      EXPECT_NEAR(s.value(row, ch.column), x, 1e-8) << "channel " << ch.column << " t " << t;
      const double r = t >= 0.1 - 1e-12 ? ch.r : 0.0;
      x = phi * x + gamma * ch.k * (r - x);
    }
  }
}

TEST(SubsystemTest, AlgebraicLoopThroughASubsystemNamesItsBlocks) {
  InputError e = LoadError(
      "file_format: 1\nblocks:\n  r: {type: constant}\n  e: {type: sum, signs: \"+-\"}\n"
      "  sub: {type: subsystem, file: loop.yaml}\n"
      "connections:\n  - r.y -> e.u0\n  - e.y -> sub.r\n  - sub.y -> e.u1\n");
  ASSERT_TRUE(e.Has(ErrorKind::kAlgebraicLoop)) << e.what();
  std::string m = e.what();
  EXPECT_NE(m.find("e, sub/k"), std::string::npos) << m;
}

TEST(SubsystemTest, IncludeCycleIsReported) {
  InputError e = LoadError("file_format: 1\nblocks:\n  a: {type: subsystem, file: self_include.yaml}\n");
  ASSERT_TRUE(e.Has(ErrorKind::kIncludeCycle)) << e.what();
  EXPECT_NE(std::string(e.what()).find("self_include.yaml -> self_include.yaml"), std::string::npos)
      << e.what();
}

TEST(SubsystemTest, MissingIncludeCitesTheFileKey) {
  InputError e = LoadError("file_format: 1\nblocks:\n  a: {type: subsystem, file: nowhere.yaml}\n");
  ASSERT_TRUE(e.Has(ErrorKind::kIncludeMissing)) << e.what();
  EXPECT_EQ(e.diagnostics()[0].loc.line, 3);
  EXPECT_EQ(e.diagnostics()[0].loc.column, 30);
}

TEST(SubsystemTest, UnknownExposedPortAndParameter) {
  InputError e = LoadError(
      "file_format: 1\nblocks:\n  c: {type: constant}\n"
      "  a: {type: subsystem, file: channel.yaml, parameters: {kk: 2}}\n"
      "connections:\n  - c.y -> a.rr\n");
  EXPECT_TRUE(e.Has(ErrorKind::kUnknownParameter)) << e.what();
  EXPECT_TRUE(e.Has(ErrorKind::kUnknownPort)) << e.what();
  std::string m = e.what();
  EXPECT_NE(m.find("did you mean 'k'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'r'"), std::string::npos) << m;
}

TEST(SubsystemTest, ErrorsInsideAnIncludedFileCiteThatFile) {
  InputError e = LoadError(
      "file_format: 1\nblocks:\n  a: {type: subsystem, file: channel.yaml, parameters: {a: [1, 2]}}\n"
      "  c: {type: constant}\nconnections: [c.y -> a.r]\n");
  // a = [1, 2] makes the leak gain two channels wide inside channel.yaml.
  ASSERT_FALSE(e.diagnostics().empty());
  bool inside = false;
  for (const Diagnostic& d : e.diagnostics())
    inside = inside || d.loc.file.find("channel.yaml") != std::string::npos;
  EXPECT_TRUE(inside) << e.what();
}

}  // namespace
}  // namespace blockflow
