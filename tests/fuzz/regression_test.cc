// Every input in tests/fuzz/regressions/ once made the loader fuzzer fail
// (a crash, a sanitizer report, an exception of the wrong type, a timeout
// or running out of memory).
// Each is replayed through the same harness as the fuzzer: it must load and
// run briefly, or end in an InputError or a SimulationError; and loaded from
// its file as the command line does, it must load or end in an InputError.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/tests/fuzz/fuzz_input.h"

namespace blockflow::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> RegressionFiles() {
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(BLOCKFLOW_FUZZ_REGRESSIONS))
    if (e.is_regular_file()) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class FuzzRegressionTest : public testing::TestWithParam<std::string> {};

const BlockRegistry& Registry() {
  static const BlockRegistry registry = BuiltinBlockRegistry();
  return registry;
}

// As the fuzzer ran it. A case that was a timeout is caught by ctest's
// TIMEOUT.
TEST_P(FuzzRegressionTest, LoadsAndRunsOrFailsWithAnInputOrSimulationError) {
  const std::string text = ReadFile(fs::path(BLOCKFLOW_FUZZ_REGRESSIONS) / GetParam());
  ASSERT_FALSE(text.empty()) << GetParam();
  EXPECT_NO_THROW(LoadAndRun(text, Registry()));
}

// As `blockflow check` reads it: from its file, whose lines the report of
// its problems quotes.
TEST_P(FuzzRegressionTest, LoadsFromItsFileOrFailsWithAnInputError) {
  const std::string path = (fs::path(BLOCKFLOW_FUZZ_REGRESSIONS) / GetParam()).string();
  EXPECT_NO_THROW({
    try {
      LoadDiagram(path, Registry());
    } catch (const InputError& e) {
      EXPECT_FALSE(e.diagnostics().empty());
    }
  });
}

std::string TestName(const testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Regressions, FuzzRegressionTest, testing::ValuesIn(RegressionFiles()),
                         TestName);

}  // namespace
}  // namespace blockflow::fuzz
