// The loader on hostile files: subsystems nested thousands deep or
// expanding exponentially, files that are not files or not diagrams,
// second documents, overlays that say more than an overlay may, and
// plugins named without consent.
#include "blockflow/engine/load/loader.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/files.h"

namespace blockflow {
namespace {

namespace fs = std::filesystem;

void Spit(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// Loads `path`; returns the error (failing the test when it loads).
InputError LoadFails(const std::string& path, const LoadOptions& options = {}) {
  try {
    LoadDiagram(path, BuiltinBlockRegistry(), options);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << " loaded";
  return InputError(ErrorKind::kBadValue, SourceLoc{}, "");
}

// level_<i>.yaml is a gain `in` that drives `uses` instances of
// level_<i+1>.yaml; the last level is a gain alone. level_0.yaml, the
// diagram, also has the constant that drives it. Returns its path.
std::string WriteChain(const TemporaryDirectory& dir, int levels, int uses) {
  for (int i = 0; i <= levels; ++i) {
    std::string blocks = "  in: {type: gain, k: 1}\n", wires;
    if (i == 0) {
      blocks += "  one: {type: constant, value: 1}\n";
      wires += "  - one.y -> in.u\n";
    }
    for (int u = 0; i < levels && u < uses; ++u) {
      const std::string id = "s" + std::to_string(u);
      blocks += "  " + id + ": {type: subsystem, file: level_" + std::to_string(i + 1) + ".yaml}\n";
      wires += "  - in.y -> " + id + ".u\n";
    }
    Spit(dir.File("level_" + std::to_string(i) + ".yaml"),
         "file_format: 1\nblocks:\n" + blocks + (wires.empty() ? "" : "connections:\n" + wires) +
             (i > 0 ? "inputs: {u: in.u}\n" : ""));
  }
  return dir.File("level_0.yaml");
}

TEST(LoaderLimitsTest, SubsystemsNestedThousandsDeepAreRefusedNotAStackOverflow) {
  TemporaryDirectory dir("blockflow_loader_limits");
  const std::string top = WriteChain(dir, 3000, 1);
  InputError e = LoadFails(top);
  ASSERT_TRUE(e.Has(ErrorKind::kIncludeDepth)) << e.what();
  EXPECT_NE(std::string(e.what()).find("nest more than 64 deep"), std::string::npos) << e.what();
}

TEST(LoaderLimitsTest, SixtyFourLevelsAreAllowed) {
  TemporaryDirectory dir("blockflow_loader_limits");
  const std::string top = WriteChain(dir, 64, 1);
  LoadedDiagram d = LoadDiagram(top, BuiltinBlockRegistry());
  EXPECT_EQ(d.diagram->num_blocks(), 1 + 65);
  TemporaryDirectory deeper("blockflow_loader_limits");
  EXPECT_TRUE(LoadFails(WriteChain(deeper, 65, 1)).Has(ErrorKind::kIncludeDepth));
}

TEST(LoaderLimitsTest, AnExponentialExpansionIsRefusedBeforeAnythingIsExpanded) {
  TemporaryDirectory dir("blockflow_loader_limits");
  // 2 + 2 (2^40 - 1) = 2^41 blocks: refused at once, from 41 small files.
  const std::string top = WriteChain(dir, 40, 2);
  const auto start = std::chrono::steady_clock::now();
  InputError e = LoadFails(top);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(e.Has(ErrorKind::kTooManyBlocks)) << e.what();
  EXPECT_NE(std::string(e.what()).find("2199023255552 blocks once its subsystems are expanded, more than the 250000"),
            std::string::npos)
      << e.what();
  // Nothing was expanded: a second is far more than counting 41 files takes.
  EXPECT_LT(seconds, 5.0);
}

TEST(LoaderLimitsTest, TheBlockLimitIsAnOption) {
  TemporaryDirectory dir("blockflow_loader_limits");
  const std::string top = WriteChain(dir, 4, 2);  // 2 + 2 (1 + 2 (1 + 2 (1 + 2))) = 32 blocks
  LoadOptions options;
  options.max_blocks = 10;
  EXPECT_TRUE(LoadFails(top, options).Has(ErrorKind::kTooManyBlocks));
  options.max_blocks = 1000;
  EXPECT_NO_THROW(LoadDiagram(top, BuiltinBlockRegistry(), options));
}

TEST(LoaderLimitsTest, ASubsystemFileThatIsAFifoIsRefusedWithoutWaitingForIt) {
  TemporaryDirectory dir("blockflow_loader_limits");
  ASSERT_EQ(mkfifo(dir.File("law.yaml").c_str(), 0600), 0);
  Spit(dir.File("top.yaml"),
       "file_format: 1\nblocks:\n  src: {type: constant, value: 1}\n"
       "  law: {type: subsystem, file: law.yaml}\nconnections: [src.y -> law.u]\n");
  InputError e = LoadFails(dir.File("top.yaml"));
  ASSERT_TRUE(e.Has(ErrorKind::kIncludeMissing)) << e.what();
  EXPECT_NE(std::string(e.what()).find("is a FIFO, not a regular file"), std::string::npos) << e.what();
  EXPECT_EQ(e.diagnostics()[0].loc.line, 4);
}

TEST(LoaderLimitsTest, TheContentsOfAFileThatIsNotADiagramAreNeverShown) {
  TemporaryDirectory dir("blockflow_loader_limits");
  Spit(dir.File("secret"), "password: hunter2-SECRET\nline two: SECRET\n");
  Spit(dir.File("top.yaml"),
       "file_format: 1\nblocks:\n  src: {type: constant, value: 1}\n"
       "  law: {type: subsystem, file: secret}\nconnections: [src.y -> law.u]\n");
  InputError e = LoadFails(dir.File("top.yaml"));
  EXPECT_EQ(std::string(e.what()).find("SECRET"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("is not a blockflow diagram"), std::string::npos) << e.what();
  // A YAML map that names no file_format is not a diagram either.
  Spit(dir.File("config.yaml"), "token: SECRET-abc\n");
  Spit(dir.File("top2.yaml"),
       "file_format: 1\nblocks:\n  src: {type: constant, value: 1}\n"
       "  law: {type: subsystem, file: config.yaml}\nconnections: [src.y -> law.u]\n");
  InputError e2 = LoadFails(dir.File("top2.yaml"));
  EXPECT_EQ(std::string(e2.what()).find("SECRET"), std::string::npos) << e2.what();
}

TEST(LoaderLimitsTest, ADirectoryGivenAsTheDiagramIsNamedAsOne) {
  TemporaryDirectory dir("blockflow_loader_limits");
  InputError e = LoadFails(dir.path());
  EXPECT_NE(std::string(e.what()).find("is a directory, not a file"), std::string::npos) << e.what();
}

TEST(LoaderLimitsTest, ASecondDocumentInAnOverlayIsAnError) {
  TemporaryDirectory dir("blockflow_loader_limits");
  Spit(dir.File("d.yaml"), "file_format: 1\nparameters: {k: 1}\nblocks:\n  one: {type: constant, value: \"= k\"}\n");
  Spit(dir.File("o.yaml"), "parameters: {k: 2}\n---\nparameters: {k: 3}\n");
  LoadOptions options;
  options.overlay_files = {dir.File("o.yaml")};
  InputError e = LoadFails(dir.File("d.yaml"), options);
  ASSERT_TRUE(e.Has(ErrorKind::kYamlSyntax)) << e.what();
  EXPECT_NE(std::string(e.what()).find("a second YAML document"), std::string::npos) << e.what();
}

// yaml-cpp 0.7 reads an empty document at a ',' that stands where a value
// should start, consumes nothing, and does so again: a load that never
// ended, taking memory all the while (found by the test-file fuzzer).
TEST(LoaderLimitsTest, ACommaWhereAValueShouldStartIsASyntaxErrorNotALoadThatNeverEnds) {
  TemporaryDirectory dir("blockflow_loader_limits");
  Spit(dir.File("first.yaml"), "  ,a:\n  - b\n");
  Spit(dir.File("later.yaml"), "# no value before it\n, file_format: 1\n");
  for (const auto& [file, line] : {std::pair{"first.yaml", 1}, std::pair{"later.yaml", 2}}) {
    InputError e = LoadFails(dir.File(file));
    ASSERT_TRUE(e.Has(ErrorKind::kYamlSyntax)) << e.what();
    EXPECT_EQ(e.diagnostics()[0].loc.line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find("a value cannot start with ','"), std::string::npos) << e.what();
  }
}

TEST(LoaderLimitsTest, AnOverlayOfAnotherFormatOrWithKeysItCannotHonourIsAnError) {
  TemporaryDirectory dir("blockflow_loader_limits");
  Spit(dir.File("d.yaml"), "file_format: 1\nblocks:\n  one: {type: constant, value: 1}\n");
  Spit(dir.File("v2.yaml"), "file_format: 2\nparameters: {}\n");
  Spit(dir.File("exposes.yaml"), "outputs: {y: one.y}\nname: renamed\n");
  for (const char* overlay : {"v2.yaml", "exposes.yaml"}) {
    LoadOptions options;
    options.overlay_files = {dir.File(overlay)};
    InputError e = LoadFails(dir.File("d.yaml"), options);
    EXPECT_TRUE(e.Has(ErrorKind::kFileFormat) || e.Has(ErrorKind::kUnknownKey)) << e.what();
    EXPECT_EQ(e.diagnostics()[0].loc.file, dir.File(overlay)) << e.what();
  }
  Spit(dir.File("ok.yaml"), "file_format: 1\ndescription: a faster law\nt_end: 2\n");
  LoadOptions options;
  options.overlay_files = {dir.File("ok.yaml")};
  EXPECT_EQ(LoadDiagram(dir.File("d.yaml"), BuiltinBlockRegistry(), options).options.t_end, 2.0);
}

TEST(LoaderLimitsTest, AnImpossibleOutputsMappingIsReportedInTheSubsystemFile) {
  TemporaryDirectory dir("blockflow_loader_limits");
  Spit(dir.File("lag.yaml"),
       "file_format: 1\n"
       "blocks:\n"
       "  lag: {type: transfer_function, num: [1], den: [0.1, 1]}\n"
       "inputs: {u: lag.y}\n"
       "outputs: {y: lag.u}\n");
  Spit(dir.File("top.yaml"),
       "file_format: 1\nblocks:\n  src: {type: constant, value: 1}\n"
       "  sub: {type: subsystem, file: lag.yaml}\n  hold: {type: zoh, sample_time: 0.1}\n"
       "connections: [src.y -> sub.u, sub.y -> hold.u]\n");
  InputError e = LoadFails(dir.File("top.yaml"));
  ASSERT_EQ(e.diagnostics().size(), 2u) << e.what();
  for (const Diagnostic& d : e.diagnostics()) {
    EXPECT_EQ(d.kind, ErrorKind::kUnknownPort);
    EXPECT_EQ(d.loc.file, dir.File("lag.yaml")) << e.what();
  }
  EXPECT_NE(std::string(e.what()).find("output 'y' of this subsystem maps to 'lag.u', but block 'lag' "
                                       "(transfer_function) has no output 'u' (did you mean 'y'?); its "
                                       "outputs are: y"),
            std::string::npos)
      << e.what();
  EXPECT_NE(std::string(e.what()).find("input 'u' of this subsystem maps to 'lag.y'"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace blockflow
