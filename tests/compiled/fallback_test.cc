// What goes wrong around a compiled diagram (docs/compiled.md, "When it
// cannot be compiled") ends in one warning and the interpreter's result:
// no compiler, a compiler that fails, a cache that cannot be written, and
// cached libraries that are truncated, foreign, of another ABI or of
// another diagram. And what may go right: the second run does not compile.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "blockflow/blocks/continuous/transfer_function.h"
#include "blockflow/blocks/sources/step.h"
#include "blockflow/engine/compiled.h"
#include "blockflow/engine/diagram_builder.h"
#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

namespace fs = std::filesystem;

// Lags in a chain, `n` of them, after a step.
std::unique_ptr<Diagram> Chain(int n, const std::string& first = "tf_1") {
  DiagramBuilder b;
  b.AddBlock(std::make_unique<Step>("src", std::vector<double>{0.1}, std::vector<double>{0.0},
                                    std::vector<double>{1.0}));
  std::string previous = "src";
  for (int i = 1; i <= n; ++i) {
    const std::string name = i == 1 ? first : "tf_" + std::to_string(i);
    b.AddBlock(std::make_unique<TransferFunction>(name, std::vector<double>{1.0}, std::vector<double>{0.2 * i, 1.0}));
    b.Connect(previous, "y", name, "u");
    previous = name;
  }
  return b.Build();
}

// The last lag's log, run with `compiled` (or interpreted when nullptr).
std::vector<double> LastLag(const Diagram& d, std::shared_ptr<const CompiledDiagram> compiled) {
  SimulationOptions options;
  options.t_end = 1.0;
  options.log_dt = 0.01;
  options.solver.type = SolverConfig::Type::kOde4;
  options.solver.h = 1e-3;
  Simulator sim(d, options);
  sim.UseCompiled(std::move(compiled));
  MemorySink sink;
  sim.SetLog({{d.num_blocks() - 1, 0}}, &sink);
  sim.Run();
  return sink.values();
}

// A cached library that cannot be used is said so, removed and compiled
// again: the run is compiled, and right.
void ExpectRecompiled(const std::vector<std::string>& warnings,
                      const std::shared_ptr<const CompiledDiagram>& compiled, const std::string& why) {
  ASSERT_NE(compiled, nullptr);
  EXPECT_FALSE(compiled->from_cache);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("ignoring the cached library"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find(why), std::string::npos) << warnings[0];
}

class CompiledFallbackTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::make_unique<TemporaryDirectory>("blockflow_compiled_test");
    settings_ = CompilerSettings::Default();
    settings_.cache_dir = dir_->File("cache");
    previous_ = SetCompiledWarningHandler([this](const std::string& w) { warnings_.push_back(w); });
  }
  void TearDown() override {
    SetCompiledWarningHandler(previous_);
    if (settings_.cache_dir != "/proc/1") ::chmod(settings_.cache_dir.c_str(), 0700);
  }
  // The key's library in the cache.
  std::string Library(const Diagram& d) const {
    return settings_.cache_dir + "/" + CompiledKey(GenerateCode(d, RhsSchedule(d)).source, settings_) + ".so";
  }
  // Compiles `source` into the library `path` (in the cache).
  bool CompileInto(const std::string& path, const std::string& source) {
    fs::create_directories(settings_.cache_dir);
    const std::string src = dir_->File("library.cc");
    WriteFileAtomically(src, source);
    return RunProgram({settings_.compiler, "-shared", "-fPIC", "-o", path, src}).ok();
  }
  // Asserts that `compiled` is nullptr after exactly one warning naming `what`.
  void ExpectFallback(const std::shared_ptr<const CompiledDiagram>& compiled, const std::string& what) {
    EXPECT_EQ(compiled, nullptr);
    ASSERT_EQ(warnings_.size(), 1u);
    EXPECT_NE(warnings_[0].find(what), std::string::npos) << warnings_[0];
    EXPECT_NE(warnings_[0].find("runs interpreted"), std::string::npos) << warnings_[0];
    EXPECT_EQ(warnings_[0].find('\n'), std::string::npos) << "one line";
  }

  std::unique_ptr<TemporaryDirectory> dir_;
  CompilerSettings settings_;
  std::vector<std::string> warnings_;
  CompiledWarningHandler previous_;
};

TEST_F(CompiledFallbackTest, ASecondRunLoadsTheCachedLibraryWithoutCompiling) {
  auto d = Chain(3, "first_a");
  auto first = GetCompiledDiagram(*d, settings_);
  ASSERT_NE(first, nullptr);
  EXPECT_FALSE(first->from_cache);
  EXPECT_GT(first->compile_seconds, 0.0);
  EXPECT_TRUE(fs::exists(Library(*d)));
  // Another process would find it: this one forgets what it loaded when the
  // cache directory is named by another path to the same place.
  CompilerSettings again = settings_;
  again.cache_dir = settings_.cache_dir + "/.";
  auto second = GetCompiledDiagram(*d, again);
  ASSERT_NE(second, nullptr);
  EXPECT_TRUE(second->from_cache);
  EXPECT_EQ(second->key, first->key);
  EXPECT_TRUE(warnings_.empty());
  EXPECT_EQ(LastLag(*d, second), LastLag(*d, nullptr));
}

TEST_F(CompiledFallbackTest, TheSameStructureWithOtherParametersSharesTheLibrary) {
  // The key is of the structure: parameter values are read at run time.
  auto a = Chain(2, "same");
  DiagramBuilder b;  // the same chain, other den values
  b.AddBlock(std::make_unique<Step>("src", std::vector<double>{0.3}, std::vector<double>{1.0},
                                    std::vector<double>{-1.0}));
  b.AddBlock(std::make_unique<TransferFunction>("same", std::vector<double>{3.0}, std::vector<double>{0.7, 1.0}));
  b.AddBlock(std::make_unique<TransferFunction>("tf_2", std::vector<double>{1.0}, std::vector<double>{0.1, 2.0}));
  b.Connect("src", "y", "same", "u");
  b.Connect("same", "y", "tf_2", "u");
  auto other = b.Build();
  EXPECT_EQ(GenerateCode(*a, RhsSchedule(*a)).source, GenerateCode(*other, RhsSchedule(*other)).source);
  auto compiled = GetCompiledDiagram(*a, settings_);
  ASSERT_NE(compiled, nullptr);
  EXPECT_EQ(LastLag(*other, compiled), LastLag(*other, nullptr));
  EXPECT_NE(LastLag(*other, nullptr), LastLag(*a, nullptr));
}

TEST_F(CompiledFallbackTest, NoCompilerWarnsOnceAndRunsInterpreted) {
  auto d = Chain(2, "no_compiler");
  settings_.compiler = dir_->File("no-such-compiler");
  ExpectFallback(GetCompiledDiagram(*d, settings_), "could not be run");
  // Asked again (another simulator of a sweep): no second warning, no retry.
  EXPECT_EQ(GetCompiledDiagram(*d, settings_), nullptr);
  EXPECT_EQ(warnings_.size(), 1u);
}

TEST_F(CompiledFallbackTest, ACompilerThatFailsWarnsWithItsMessage) {
  auto d = Chain(2, "failing_compiler");
  // A "compiler" that complains and fails, as one would on bad code.
  const std::string script = dir_->File("cc.sh");
  WriteFileAtomically(script, "#!/bin/sh\necho 'diagram.cc:1: error: something is wrong' >&2\nexit 1\n");
  ::chmod(script.c_str(), 0755);
  settings_.compiler = script;
  ExpectFallback(GetCompiledDiagram(*d, settings_), "error: something is wrong");
  EXPECT_FALSE(fs::exists(Library(*d)));
  EXPECT_TRUE(fs::is_empty(settings_.cache_dir)) << "a failed compile leaves nothing in the cache";
}

TEST_F(CompiledFallbackTest, ACacheThatCannotBeWrittenWarnsAndRunsInterpreted) {
  auto d = Chain(2, "read_only");
  if (::geteuid() != 0) {
    fs::create_directories(settings_.cache_dir);
    ::chmod(settings_.cache_dir.c_str(), 0500);
  } else {
    // Root writes to any directory but the kernel's own: a process's
    // directory under /proc is not writable, even by root.
    settings_.cache_dir = "/proc/1";
    if (::access("/proc/1", W_OK) == 0) GTEST_SKIP() << "no directory here that root cannot write";
  }
  ExpectFallback(GetCompiledDiagram(*d, settings_), "not writable");
}

TEST_F(CompiledFallbackTest, ACacheOthersMayWriteIsNotUsed) {
  // A library there could be anyone's code.
  auto d = Chain(2, "shared_cache");
  fs::create_directories(settings_.cache_dir);
  ::chmod(settings_.cache_dir.c_str(), 0777);
  ExpectFallback(GetCompiledDiagram(*d, settings_), "may be written by other users");
  EXPECT_TRUE(fs::is_empty(settings_.cache_dir));
}

TEST_F(CompiledFallbackTest, ACachedLibraryOthersMayWriteIsCompiledAgain) {
  auto d = Chain(2, "shared_library");
  fs::create_directories(settings_.cache_dir);
  const std::string lib = Library(*d);
  CompileDiagramTo(*d, lib, "", settings_);
  ::chmod(lib.c_str(), 0666);
  auto compiled = GetCompiledDiagram(*d, settings_);
  ExpectRecompiled(warnings_, compiled, "may be written by other users");
  EXPECT_EQ(fs::status(lib).permissions() & (fs::perms::group_write | fs::perms::others_write), fs::perms::none);
}

TEST_F(CompiledFallbackTest, ACacheThatIsAFileWarnsAndRunsInterpreted) {
  auto d = Chain(2, "cache_is_file");
  WriteFileAtomically(settings_.cache_dir, "not a directory");
  ExpectFallback(GetCompiledDiagram(*d, settings_), "cannot be made");
}

TEST_F(CompiledFallbackTest, ATruncatedCachedLibraryIsCompiledAgain) {
  auto d = Chain(2, "truncated");
  // Compiled into the cache's place but not loaded (truncating a library
  // this process has mapped would pull its pages away), then cut short.
  fs::create_directories(settings_.cache_dir);
  const std::string lib = Library(*d);
  CompileDiagramTo(*d, lib, "", settings_);
  fs::resize_file(lib, 100);
  auto again = GetCompiledDiagram(*d, settings_);
  ExpectRecompiled(warnings_, again, "not a loadable library");
  EXPECT_EQ(LastLag(*d, again), LastLag(*d, nullptr));
}

TEST_F(CompiledFallbackTest, AForeignLibraryInTheCacheIsCompiledAgain) {
  auto d = Chain(2, "foreign");
  // A library, but not a compiled diagram.
  ASSERT_TRUE(CompileInto(Library(*d), "extern \"C\" int something() { return 1; }\n"));
  auto compiled = GetCompiledDiagram(*d, settings_);
  ExpectRecompiled(warnings_, compiled, "is not a compiled diagram");
  EXPECT_EQ(LastLag(*d, compiled), LastLag(*d, nullptr));
}

TEST_F(CompiledFallbackTest, ALibraryOfAnotherAbiInTheCacheIsCompiledAgain) {
  auto d = Chain(2, "other_abi");
  ASSERT_TRUE(CompileInto(Library(*d),
                          "extern \"C\" int blockflow_compiled_abi() { return 999; }\n"
                          "extern \"C\" const char* blockflow_compiled_key() { return \"x\"; }\n"
                          "extern \"C\" void blockflow_compiled_rhs(const void*, double, const double*, double*) {}\n"));
  auto compiled = GetCompiledDiagram(*d, settings_);
  ExpectRecompiled(warnings_, compiled, "ABI version 999");
  EXPECT_EQ(LastLag(*d, compiled), LastLag(*d, nullptr));
}

TEST_F(CompiledFallbackTest, TheLibraryOfAnotherDiagramInTheCacheIsCompiledAgain) {
  // Another structure's library, put where this one's belongs: its key
  // gives it away, and it is never called.
  auto other = Chain(3, "other_structure");
  auto d = Chain(2, "this_structure");
  auto other_compiled = GetCompiledDiagram(*other, settings_);
  ASSERT_NE(other_compiled, nullptr);
  fs::copy_file(other_compiled->path, Library(*d));
  auto compiled = GetCompiledDiagram(*d, settings_);
  ExpectRecompiled(warnings_, compiled, "another diagram structure");
  EXPECT_EQ(LastLag(*d, compiled), LastLag(*d, nullptr));
}

TEST_F(CompiledFallbackTest, AnExplicitLibraryForAnotherDiagramIsRefused) {
  auto d = Chain(2, "explicit_a");
  auto other = Chain(2, "explicit_b");
  const std::string lib = dir_->File("a.so");
  CompileDiagramTo(*d, lib, dir_->File("a.cc"), settings_);
  EXPECT_NE(LoadCompiledDiagram(*d, lib, settings_), nullptr);
  EXPECT_EQ(LastLag(*d, LoadCompiledDiagram(*d, lib, settings_)), LastLag(*d, nullptr));
  try {
    LoadCompiledDiagram(*other, lib, settings_);
    FAIL() << "loaded another diagram's library";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find("another diagram structure"), std::string::npos) << e.what();
  }
  // The source written beside it is the one compiled.
  EXPECT_TRUE(fs::exists(dir_->File("a.cc")));
}

}  // namespace
}  // namespace blockflow
