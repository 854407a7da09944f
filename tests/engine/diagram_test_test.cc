// The diagram-test runner: each kind of expectation measures what its
// closed form says, a broken expectation fails with its measured value,
// a malformed test file is bad input, golden files round-trip, and the
// JUnit report counts the failures.
#include "engine/diagram_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "blocks/register.h"

namespace blockflow {
namespace {

namespace fs = std::filesystem;
const std::string kDir = std::string(BLOCKFLOW_SOURCE_DIR) + "/tests/diagram_tests/";

class DiagramTestTest : public ::testing::Test {
 protected:
  // Writes a test file next to the diagrams of tests/diagram_tests (in a
  // temporary copy of that folder) and runs it.
  DiagramTestResult RunText(const std::string& text, const DiagramTestOptions& options = {}) {
    const std::string path = dir_ + "/case.test.yaml";
    std::ofstream(path) << text;
    return RunDiagramTest(path, registry_, options);
  }
  static double Measured(const ExpectationResult& r) {
    // "37.2 %", "1.09 s", "max |y| = 1", "rms = 0.1": the first number after '='
    // or at the start.
    std::string s = r.measured;
    size_t eq = s.rfind("= ");
    return std::strtod(s.c_str() + (eq == std::string::npos ? 0 : eq + 2), nullptr);
  }
  void SetUp() override {
    dir_ = ::testing::TempDir() + "/diagram_test_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* f : {"lag.yaml", "second_order.yaml"}) fs::copy_file(kDir + f, dir_ + "/" + f);
  }

  std::string dir_;
  BlockRegistry registry_ = BuiltinBlockRegistry();
};

TEST_F(DiagramTestTest, StepMetricsOfALagMatchTheClosedForm) {
  DiagramTestResult r = RunText(R"(
file_format: 1
diagram: lag.yaml
expect:
  - rise_time: lag.y
    target: 1
    max: 10
  - settling_time: lag.y
    target: 1
    max: 10
  - overshoot: lag.y
    target: 1
    max_percent: 10
  - metric: lag.y
    of: itae
    minus: 1
    max: 10
)");
  ASSERT_TRUE(r.passed()) << r.failure;
  const double tau = 0.5;
  EXPECT_NEAR(Measured(r.expectations[0]), tau * std::log(9.0), 1e-5);
  EXPECT_NEAR(Measured(r.expectations[1]), tau * std::log(50.0), 1e-5);
  EXPECT_EQ(Measured(r.expectations[2]), 0.0);
  EXPECT_NEAR(Measured(r.expectations[3]), tau * tau * (1 - 11 * std::exp(-10.0)), 1e-6);
}

TEST_F(DiagramTestTest, OvershootOfASecondOrderSystemIsExpOfMinusZetaPiOverRoot) {
  DiagramTestResult r = RunText(R"(
file_format: 1
diagram: second_order.yaml
expect:
  - overshoot: sys.y
    target: 2
    max_percent: 100
  - final: sys.y
    value: 2
    tol: 0.01
)");
  ASSERT_TRUE(r.passed()) << r.failure;
  const double zeta = 0.3;
  const double expected = 100 * std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));
  // The peak is sampled every 0.5 ms: within 1e-4 of the continuous peak.
  EXPECT_NEAR(Measured(r.expectations[0]), expected, 1e-3);
}

TEST_F(DiagramTestTest, ABrokenExpectationFailsAndReportsItsMeasuredValue) {
  DiagramTestResult r = RunDiagramTest(kDir + "broken_expectation.test.yaml", registry_);
  EXPECT_FALSE(r.passed());
  ASSERT_EQ(r.expectations.size(), 2u);
  EXPECT_FALSE(r.expectations[0].passed);
  EXPECT_TRUE(r.expectations[1].passed);
  EXPECT_NEAR(Measured(r.expectations[0]), 1 - std::exp(-10.0), 1e-6);
  EXPECT_EQ(r.expectations[0].bound, "2 +- 0.01");
  std::ostringstream os;
  PrintDiagramTestResult(r, os);
  EXPECT_NE(os.str().find("FAIL  final lag.y  measured 0.999955"), std::string::npos) << os.str();
}

TEST_F(DiagramTestTest, AMalformedTestFileIsBadInputCitingItsPlace) {
  try {
    RunDiagramTest(kDir + "bad_field.test.yaml", registry_);
    FAIL() << "ran";
  } catch (const InputError& e) {
    ASSERT_TRUE(e.Has(ErrorKind::kUnknownKey)) << e.what();
    EXPECT_EQ(e.diagnostics()[0].loc.line, 6);
    EXPECT_NE(std::string(e.what()).find("did you mean 'value'"), std::string::npos);
  }
  try {
    RunText("file_format: 1\ndiagram: lag.yaml\nexpect:\n  - final: lag.nope\n    value: 1\n    tol: 1\n");
    FAIL() << "ran";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.Has(ErrorKind::kUnknownPort)) << e.what();
    EXPECT_EQ(e.diagnostics()[0].loc.line, 4);
  }
}

TEST_F(DiagramTestTest, AFailingSimulationFailsEveryExpectation) {
  std::ofstream(dir_ + "/diverges.yaml")
      << "file_format: 1\nt_end: 10\nblocks:\n  x: {type: integrator, initial: 1}\n"
         "  k: {type: gain, k: 1000}\nconnections: [x.y -> k.u, k.y -> x.u]\n"
         "log: {signals: [x.y], log_dt: 0.1}\n";
  DiagramTestResult r = RunText("file_format: 1\ndiagram: diverges.yaml\nexpect:\n"
                                "  - bound: x.y\n    max_abs: 1e300\n");
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.failure.find("in block 'x'"), std::string::npos) << r.failure;
}

TEST_F(DiagramTestTest, GoldenFilesRoundTripAndCatchADifference) {
  const std::string test = "file_format: 1\ndiagram: lag.yaml\nexpect:\n"
                           "  - golden: lag.golden.csv\n    tol: 1e-9\n";
  DiagramTestResult missing = RunText(test);
  EXPECT_FALSE(missing.passed());
  DiagramTestOptions update;
  update.update_golden = true;
  EXPECT_TRUE(RunText(test, update).passed());
  EXPECT_TRUE(RunText(test).passed());
  // The same golden against a slower lag fails, and says where.
  std::string text;
  {
    std::ifstream in(dir_ + "/lag.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  text.replace(text.find("[0.5, 1]"), 8, "[0.51, 1]");
  std::ofstream(dir_ + "/lag.yaml") << text;
  DiagramTestResult changed = RunText(test);
  ASSERT_FALSE(changed.passed());
  EXPECT_NE(changed.expectations[0].measured.find("lag.y[0]"), std::string::npos)
      << changed.expectations[0].measured;
}

TEST_F(DiagramTestTest, JUnitReportCountsTheFailures) {
  std::vector<DiagramTestResult> results = {
      RunDiagramTest(kDir + "broken_expectation.test.yaml", registry_),
      RunDiagramTest(kDir + "lag.test.yaml", registry_)};
  EXPECT_TRUE(results[1].passed());
  const std::string path = dir_ + "/junit.xml";
  WriteJUnit(results, path);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  EXPECT_NE(xml.find("<testsuites name=\"blockflow\" tests=\"10\" failures=\"1\">"), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<failure message=\"measured 0.999955, expected 2 +- 0.01\">"), std::string::npos)
      << xml;
}

TEST_F(DiagramTestTest, DirectoriesAreSearchedForTestFilesInOrder) {
  std::vector<std::string> files = FindDiagramTests({kDir});
  ASSERT_EQ(files.size(), 3u);
  EXPECT_NE(files[0].find("bad_field.test.yaml"), std::string::npos);
  EXPECT_NE(files[2].find("lag.test.yaml"), std::string::npos);
  EXPECT_THROW(FindDiagramTests({kDir + "nowhere"}), InputError);
}

}  // namespace
}  // namespace blockflow
