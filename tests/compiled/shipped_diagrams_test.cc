// Every shipped diagram runs compiled to the interpreter's log, bit for bit
// (docs/compiled.md: the interpreter is the reference).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/study/test_runner.h"
#include "blockflow/tests/compiled/compiled_test_util.h"

namespace blockflow::testing {
namespace {

namespace fs = std::filesystem;

// The diagrams under diagrams/ and examples/: YAML files that are not
// overlays, studies or tests, and that load on their own (a subsystem's
// file does not).
std::vector<std::string> ShippedDiagrams() {
  std::vector<std::string> files;
  for (const char* dir : {"diagrams", "examples"}) {
    for (const auto& entry : fs::recursive_directory_iterator(std::string(BLOCKFLOW_SOURCE_DIR) + "/" + dir)) {
      const std::string name = entry.path().filename().string();
      if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
      bool other = false;
      for (const char* kind : {".params.", ".sweep.", ".tune.", ".test."}) other = other || name.find(kind) != std::string::npos;
      if (!other) files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(CompiledShippedDiagrams, EveryShippedDiagramLogsWhatTheInterpreterLogs) {
  int compared = 0, compiled_calls = 0, interpreted_calls = 0;
  for (const std::string& file : ShippedDiagrams()) {
    LoadedDiagram d;
    try {
      d = LoadDiagram(file, BuiltinBlockRegistry());
    } catch (const InputError& e) {
      continue;  // a subsystem's file, or one that needs a plugin
    }
    const CompiledComparison c = ExpectCompiledMatches(d, file);
    EXPECT_GT(c.rows, 1u) << file;
    compiled_calls += c.compiled_calls;
    interpreted_calls += c.interpreted_calls;
    ++compared;
  }
  EXPECT_GE(compared, 30);
  // Most of the schedules' calls have a compiled form.
  EXPECT_GT(compiled_calls, 0);
  RecordProperty("compared", compared);
  RecordProperty("compiled_calls", compiled_calls);
  RecordProperty("interpreted_calls", interpreted_calls);
  std::cout << compared << " diagrams; " << compiled_calls << " calls compiled, " << interpreted_calls
            << " interpreted\n";
}

TEST(CompiledShippedDiagrams, EveryDiagramTestsDiagramLogsWhatTheInterpreterLogs) {
  // The diagrams of the shipped diagram tests, with their overrides, and
  // the runner's own lag test; and the tests' results, measured either way.
  std::vector<std::string> tests = FindDiagramTests({std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/tests"});
  tests.push_back(std::string(BLOCKFLOW_SOURCE_DIR) + "/tests/diagram_tests/lag.test.yaml");
  ASSERT_GE(tests.size(), 5u);
  const BlockRegistry registry = BuiltinBlockRegistry();
  for (const std::string& test : tests) {
    ExpectCompiledMatches(LoadTestDiagram(test, registry), test);
    DiagramTestOptions compiled;
    compiled.load.compiled = true;
    const DiagramTestResult a = RunDiagramTest(test, registry), b = RunDiagramTest(test, registry, compiled);
    EXPECT_TRUE(a.passed()) << test;
    ASSERT_EQ(a.expectations.size(), b.expectations.size()) << test;
    for (size_t i = 0; i < a.expectations.size(); ++i) {
      EXPECT_EQ(a.expectations[i].measured, b.expectations[i].measured) << test << ": " << a.expectations[i].signal;
      EXPECT_EQ(a.expectations[i].passed, b.expectations[i].passed) << test;
    }
  }
}

}  // namespace
}  // namespace blockflow::testing
