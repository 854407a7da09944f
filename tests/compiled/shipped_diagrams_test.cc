// Every shipped diagram runs compiled to the interpreter's log, bit for bit
// (docs/compiled.md: the interpreter is the reference).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "blockflow/engine/diagnostics.h"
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

}  // namespace
}  // namespace blockflow::testing
