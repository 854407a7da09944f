// The diagram-test runner: each kind of expectation measures what its
// closed form says, a broken expectation fails with its measured value,
// a malformed test file is bad input, golden files round-trip, and the
// JUnit report counts the failures. No expectation passes vacuously, golden
// files are written only where allowed and whole, the JUnit report is
// escaped and checked when written, and an interrupt stops the tests.
#include "blockflow/engine/study/test_runner.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/block.h"
#include "blockflow/engine/files.h"
#include "blockflow/tests/engine/file_size_limit.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"
#include "blockflow/blocks/testing.h"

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
    dir_ = fs::path(::testing::TempDir() + "/diagram_test_" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name())
               .lexically_normal()
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* f : {"lag.yaml", "second_order.yaml"}) fs::copy_file(kDir + f, dir_ + "/" + f);
  }

  std::string dir_;
  BlockRegistry registry_ = BuiltinBlockRegistry();
};

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The InputError a test file gives, or a failure when it runs.
InputError BadInputOf(const std::function<void()>& run) {
  try {
    run();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "ran without an InputError";
  return InputError({});
}

using testing::FileSizeLimit;

// Forgets an interrupt request when the test ends, passed or not.
struct ClearInterruptAtExit {
  ~ClearInterruptAtExit() { ClearInterrupt(); }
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

// chatter is the mean |y_k - y_(k-1)| over the samples at the period's hits:
// x[k+1] = -x[k] from x[0] = 1 at 0.1 s flips by 2 every hit, while the
// lag beside it makes the log sample between hits too (log_dt 0.025), where
// y holds: without the period those samples count, 2 / 4 on average.
TEST_F(DiagramTestTest, ChatterIsTheMeanChangePerSampleAtThePeriodsHits) {
  std::ofstream(dir_ + "/flip.yaml") << "file_format: 1\nt_end: 2\nlog_dt: 0.025\nblocks:\n"
                                        "  x: {type: discrete_state_space, A: [[-1]], B: [[0]], C: [[1]], "
                                        "initial: 1, sample_time: 0.1}\n  u: {type: constant, value: 0}\n"
                                        "connections: [u.y -> x.u]\nlog: [x.y]\n";
  DiagramTestResult r = RunText(R"(
file_format: 1
diagram: flip.yaml
expect:
  - metric: x.y
    of: chatter
    period: 0.1
    min: 1.999
    max: 2.001
  - metric: x.y
    of: chatter
    from: 0.5
    to: 1.5
    max: 0.51
)");
  ASSERT_TRUE(r.passed()) << r.failure;
  EXPECT_DOUBLE_EQ(Measured(r.expectations[0]), 2.0);
  EXPECT_NEAR(Measured(r.expectations[1]), 0.5, 1e-12);
  for (const char* bad : {"    of: chatter\n    period: -0.1\n    max: 3\n", "    of: rms\n    period: 0.1\n    max: 3\n"}) {
    try {
      RunText(std::string("file_format: 1\ndiagram: flip.yaml\nexpect:\n  - metric: x.y\n") + bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("case.test.yaml:6:13: error"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("period"), std::string::npos) << e.what();
    }
  }
}

TEST_F(DiagramTestTest, ValuesArePrintedInTheUnitTheyAreWrittenIn) {
  // The lag ends at 1 - exp(-10) rad = 57.2932 deg; it settles into 2 %
  // at tau ln(50) = 1956.01 ms.
  DiagramTestResult r = RunText(R"(
file_format: 1
diagram: lag.yaml
expect:
  - final: lag.y
    value: "57 deg"
    tol: "2 deg"
  - band: lag.y
    around: "57.2958 deg"
    within: "3 deg"
    after: "3000 ms"
  - settling_time: lag.y
    target: 1
    max: "2500 ms"
  - bound: lag.y
    max_abs: "60 deg"
  - metric: lag.y
    of: rms
    minus: "57.2958 deg"
    from: 4
    max: "0.05 deg"
    min: 0
  - final: lag.y
    value: 1
    tol: "2 deg"
)");
  ASSERT_TRUE(r.passed()) << r.failure;
  ASSERT_EQ(r.expectations.size(), 6u);
  EXPECT_EQ(r.expectations[0].measured, "57.2932 deg");
  EXPECT_EQ(r.expectations[0].bound, "57 deg ± 2 deg");
  EXPECT_EQ(r.expectations[1].bound, "<= 3 deg for t >= 3000 ms");
  EXPECT_EQ(r.expectations[1].measured.substr(r.expectations[1].measured.size() - 4), " deg");
  EXPECT_EQ(r.expectations[2].measured, "1956.01 ms");
  EXPECT_EQ(r.expectations[2].bound, "<= 2500 ms (band 2 %)");
  EXPECT_EQ(r.expectations[3].measured, "max |y| = 57.2932 deg");
  EXPECT_EQ(r.expectations[3].bound, "<= 60 deg");
  EXPECT_EQ(r.expectations[4].bound, "in [0, 0.05 deg]");
  // A value without a unit is SI, and the measured value too.
  EXPECT_EQ(r.expectations[5].measured, "0.999955");
  EXPECT_EQ(r.expectations[5].bound, "1 ± 2 deg");
  std::ostringstream os;
  PrintDiagramTestResult(r, os);
  EXPECT_NE(os.str().find("PASS  final lag.y          measured 57.2932 deg, expected 57 deg ± 2 deg"),
            std::string::npos)
      << os.str();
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
  EXPECT_EQ(r.expectations[0].bound, "2 ± 0.01");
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
  EXPECT_NE(xml.find("<failure message=\"measured 0.999955, expected 2 ± 0.01\">"), std::string::npos)
      << xml;
}

TEST_F(DiagramTestTest, DirectoriesAreSearchedForTestFilesInOrder) {
  std::vector<std::string> files = FindDiagramTests({kDir});
  ASSERT_EQ(files.size(), 3u);
  EXPECT_NE(files[0].find("bad_field.test.yaml"), std::string::npos);
  EXPECT_NE(files[2].find("lag.test.yaml"), std::string::npos);
  EXPECT_THROW(FindDiagramTests({kDir + "nowhere"}), InputError);
}

TEST_F(DiagramTestTest, DiagramRunRefusesMalformedNamesAndIndicesBeyondThePort) {
  DiagramRun run = BuiltinDiagramRun(dir_ + "/lag.yaml");
  auto message = [&](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(message([&] { run.Log("lag.y[-1]"); }),
            "'lag.y[-1]': the index must be a whole number >= 0, got '-1'");
  EXPECT_EQ(message([&] { run.Log("lag.y[abc]"); }),
            "'lag.y[abc]': the index must be a whole number >= 0, got 'abc'");
  EXPECT_EQ(message([&] { run.Log("lag.y[1"); }),
            "'lag.y[1': expected block.port[i], with one index in brackets at the end");
  EXPECT_EQ(message([&] { run.Log("lag.y[1]"); }), "'lag.y[1]': lag.y has width 1, so its index is 0 to 0");
  run.Run();
  EXPECT_EQ(message([&] { run.Signal("lag.y[-1]"); }),
            "'lag.y[-1]': the index must be a whole number >= 0, got '-1'");
  EXPECT_FALSE(run.HasSignal("lag.y[-1]"));
  EXPECT_EQ(run.Signal("lag.y"), run.Signal("lag.y[0]"));

  std::ofstream(dir_ + "/gain.yaml") << "file_format: 1\nt_end: 1\nblocks:\n  u: {type: step, time: 0, final: [1, 1]}\n"
                                        "  k: {type: gain, k: [1, 2]}\nconnections: [u.y -> k.u]\n";
  DiagramRun gains = BuiltinDiagramRun(dir_ + "/gain.yaml");
  EXPECT_EQ(message([&] { gains.Set("k.k[-1]", {3.0}); }),
            "'k.k[-1]': the index must be a whole number >= 0, got '-1'");
  EXPECT_EQ(message([&] { gains.Set("k.k[x]", {3.0}); }),
            "'k.k[x]': the index must be a whole number >= 0, got 'x'");
  EXPECT_EQ(message([&] { gains.Set("k.k[1]", {3.0}); }), "no error");
}

TEST_F(DiagramTestTest, ASignalNameThatDoesNotParseIsBadInputAtItsPlace) {
  const struct {
    const char* expectation;
    int line, column;
    const char* says;
  } cases[] = {
      {"  - final: lag.y[-1]\n    value: 1\n    tol: 1\n", 4, 12, "the index must be a whole number >= 0, got '-1'"},
      {"  - final: lag.y[abc]\n    value: 1\n    tol: 1\n", 4, 12, "got 'abc'"},
      {"  - final: lag.y[1\n    value: 1\n    tol: 1\n", 4, 12, "with one index in brackets at the end"},
      {"  - band: lag.y\n    around: u.y[-1]\n    within: 1\n", 5, 13, "'u.y[-1]': the index must be"},
      {"  - metric: lag.y\n    of: rms\n    minus: u.y[x]\n    max: 1\n", 6, 12, "'u.y[x]'"},
  };
  for (const auto& c : cases) {
    InputError e = BadInputOf([&] { RunText(std::string("file_format: 1\ndiagram: lag.yaml\nexpect:\n") + c.expectation); });
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_TRUE(e.Has(ErrorKind::kBadValue)) << e.what();
    EXPECT_EQ(e.diagnostics()[0].loc.line, c.line) << e.what();
    EXPECT_EQ(e.diagnostics()[0].loc.column, c.column) << e.what();
    EXPECT_NE(e.diagnostics()[0].message.find(c.says), std::string::npos) << e.what();
  }
}

TEST_F(DiagramTestTest, ExpectationsThatCouldNeverFailOrNeverPassAreBadInputAtTheField) {
  // lag.yaml runs to t_end = 5 s (2 s where the test file says so); the
  // field at fault is always on line 5.
  const struct {
    const char* expectation;
    int column;
    const char* says;
  } cases[] = {
      {"final: lag.y\n    tol: -0.1\n    value: 1", 10, "final tol: expected a number >= 0, got '-0.1'"},
      {"band: lag.y\n    within: -1\n    around: 1", 13, "band within: expected a number >= 0, got '-1'"},
      {"bound: lag.y\n    max_abs: -1", 14, "bound max_abs: expected a number >= 0"},
      {"golden: lag.golden.csv\n    tol: -1e-6", 10, "golden tol: expected a number >= 0, got '-1e-6'"},
      {"golden: lag.golden.csv\n    rtol: -1", 11, "golden rtol: expected a number >= 0"},
      {"overshoot: lag.y\n    max_percent: -5\n    target: 1", 18, "overshoot max_percent: expected a percentage >= 0"},
      {"settling_time: lag.y\n    max: -1\n    target: 1", 10, "settling_time max: expected a time >= 0"},
      {"settling_time: lag.y\n    band_percent: 0\n    target: 1\n    max: 1", 19,
       "band_percent: expected a percentage above 0 and below 100, got '0'"},
      {"settling_time: lag.y\n    band_percent: 100\n    target: 1\n    max: 1", 19, "got '100'"},
      {"settling_time: lag.y\n    step_time: 6\n    target: 1\n    max: 1", 16,
       "step_time: expected a time from 0 to t_end = 5 s, got '6'"},
      {"rise_time: lag.y\n    max: -0.5\n    target: 1", 10, "rise_time max: expected a time >= 0"},
      {"rise_time: lag.y\n    from_percent: -1\n    target: 1\n    max: 1", 19,
       "from_percent: expected a percentage from 0 to 100, got '-1'"},
      {"rise_time: lag.y\n    to_percent: 101\n    target: 1\n    max: 1", 17, "got '101'"},
      {"rise_time: lag.y\n    to_percent: 50\n    from_percent: 60\n    target: 1\n    max: 1", 17,
       "to_percent: expected more than from_percent (60 %), got '50'"},
      {"rise_time: lag.y\n    from_percent: 95\n    target: 1\n    max: 1", 19,
       "from_percent: expected less than to_percent (90 %), got '95'"},
      {"overshoot: lag.y\n    initial: 1\n    target: 1\n    max_percent: 1", 14,
       "initial: expected a value other than target (1): there is no step to measure"},
      {"metric: lag.y\n    max: 0.1\n    min: 0.2\n    of: rms", 10, "metric max: expected at least min (0.2), got '0.1'"},
      {"band: lag.y\n    after: 6\n    around: 1\n    within: 1", 12,
       "band after: expected a time before the end of the run (the run ends at t_end = 5 s), got '6'"},
      {"bound: lag.y\n    from: 5.5\n    max_abs: 1", 11, "bound from: expected a time before the end of the run"},
      {"bound: lag.y\n    to: -1\n    max_abs: 1", 9, "bound to: expected a time >= 0 (the run starts at t = 0), got '-1'"},
      {"bound: lag.y\n    to: 2\n    from: 3\n    max_abs: 1", 9, "bound to: expected a time after from (3 s), got '2'"},
      {"metric: lag.y\n    to: 2\n    from: 2\n    of: rms\n    max: 1", 9,
       "metric to: expected a window of positive width (from = to = 2 s)"},
      {"golden: lag.golden.csv\n    columns: {\"lag.y[0]\": -1}", 27,
       "golden columns lag.y[0]: expected a number >= 0, got '-1'"},
      {"golden: lag.golden.csv\n    columns: {\"lag.y[0]\": abc}", 27, "golden columns lag.y[0]"},
      {"golden: lag.golden.csv\n    columns: [1e-6]", 14, "golden columns: expected a map"},
      {"golden: lag.golden.csv\n    columns: {\"lag.y[-1]\": 1e-6}", 15, "the index must be a whole number"},
  };
  for (const auto& c : cases) {
    InputError e = BadInputOf(
        [&] { RunText(std::string("file_format: 1\ndiagram: lag.yaml\nexpect:\n  - ") + c.expectation + "\n"); });
    ASSERT_FALSE(e.diagnostics().empty()) << c.expectation;
    const Diagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.loc.line, 5) << e.what();
    EXPECT_EQ(d.loc.column, c.column) << e.what();
    EXPECT_NE(d.message.find(c.says), std::string::npos) << e.what();
  }
  // The test file's t_end is the run's.
  InputError e = BadInputOf([&] {
    RunText("file_format: 1\ndiagram: lag.yaml\nt_end: 2\nexpect:\n  - bound: lag.y\n    from: 3\n    max_abs: 1\n");
  });
  EXPECT_NE(std::string(e.what()).find("t_end = 2 s"), std::string::npos) << e.what();
}

TEST_F(DiagramTestTest, AWindowWithoutALoggedSampleIsBadInputNotAFailure) {
  // lag.yaml logs every millisecond: [0.0002, 0.0008] holds no row.
  DiagramTestResult r = RunText(R"(
file_format: 1
diagram: lag.yaml
expect:
  - bound: lag.y
    from: 0.0002
    to: 0.0008
    max_abs: 1
  - overshoot: lag.y
    target: 0
    max_percent: 10
  - final: lag.y
    value: 2
    tol: 0.01
)");
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(r.bad_input());
  ASSERT_EQ(r.expectations.size(), 3u);
  EXPECT_TRUE(r.expectations[0].bad_input);
  EXPECT_FALSE(r.expectations[0].passed);
  EXPECT_EQ(r.expectations[0].loc.line, 6);
  EXPECT_EQ(r.expectations[0].loc.column, 11);
  EXPECT_EQ(r.expectations[0].measured,
            "no logged sample in [0.0002, 0.0008] s (the rows nearest are at t = 0 and 0.001 s); widen the "
            "window or log more often (log_dt)");
  // The lag starts at 0: a step to 0 is no step.
  EXPECT_TRUE(r.expectations[1].bad_input);
  EXPECT_EQ(r.expectations[1].measured, "no step to measure: the first sample, 0, is already the target");
  EXPECT_FALSE(r.expectations[2].bad_input);
  EXPECT_FALSE(r.expectations[2].passed);
  std::ostringstream os;
  PrintDiagramTestResult(r, os);
  EXPECT_NE(os.str().find("  BAD   bound lag.y      " + dir_ + "/case.test.yaml:6:11: no logged sample"),
            std::string::npos)
      << os.str();
  EXPECT_NE(os.str().find("3 expectations, 1 failed, 2 bad input"), std::string::npos) << os.str();

  // Bad input wins over a failure: exit code 2.
  std::ostringstream out, err;
  DiagramTestReport report = RunDiagramTests({dir_ + "/case.test.yaml"}, registry_, {}, out, err);
  EXPECT_EQ(report.ExitCode(), 2);
  const std::string xml = JUnitXml(report.results);
  EXPECT_NE(xml.find("tests=\"3\" failures=\"1\" errors=\"2\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<error type=\"bad-input\" message=\"" + dir_ + "/case.test.yaml:6:11: no logged sample"),
            std::string::npos)
      << xml;
}

TEST_F(DiagramTestTest, UpdatingAGoldenOutsideTheTestFilesDirectoryIsRefused) {
  DiagramTestOptions update;
  update.update_golden = true;
  const std::string outside = dir_ + "_outside";
  fs::remove_all(outside);
  fs::create_directories(outside);
  // Through "..", and through a symbolic link that leads out.
  fs::create_directory_symlink(outside, dir_ + "/link");
  for (const std::string& golden : {"../" + fs::path(outside).filename().string() + "/lag.csv", std::string("link/lag.csv")}) {
    const std::string test = "file_format: 1\ndiagram: lag.yaml\nexpect:\n  - golden: " + golden + "\n";
    InputError e = BadInputOf([&] { RunText(test, update); });
    ASSERT_TRUE(e.Has(ErrorKind::kOutOfRange)) << e.what();
    EXPECT_EQ(e.diagnostics()[0].loc.line, 4);
    EXPECT_EQ(e.diagnostics()[0].loc.column, 13);
    EXPECT_NE(e.diagnostics()[0].message.find("pass --golden-dir DIR to allow writing golden files under DIR"),
              std::string::npos)
        << e.what();
    EXPECT_FALSE(fs::exists(outside + "/lag.csv"));
    // Reading it stays allowed: the file is missing, a failure, not bad input.
    DiagramTestResult read = RunText(test);
    EXPECT_FALSE(read.passed());
    EXPECT_EQ(read.expectations[0].measured, "no golden file");
  }
  // Nor over one of the test's inputs, even in its directory.
  InputError e = BadInputOf([&] { RunText("file_format: 1\ndiagram: lag.yaml\nexpect:\n  - golden: lag.yaml\n", update); });
  EXPECT_NE(std::string(e.what()).find("it is one of the inputs"), std::string::npos) << e.what();
  EXPECT_NE(ReadText(dir_ + "/lag.yaml").find("transfer_function"), std::string::npos);
}

TEST_F(DiagramTestTest, GoldenDirAllowsWritingUnderItAndTheGoldenIsWhatCsvSinkWrites) {
  const std::string golden_dir = dir_ + "_goldens";
  fs::remove_all(golden_dir);
  DiagramTestOptions update;
  update.update_golden = true;
  update.golden_dir = golden_dir;
  const std::string test = "file_format: 1\ndiagram: lag.yaml\nexpect:\n  - golden: ../" +
                           fs::path(golden_dir).filename().string() + "/sub/lag.csv\n    tol: 1e-12\n";
  DiagramTestResult r = RunText(test, update);
  ASSERT_TRUE(r.passed()) << r.expectations[0].measured;
  const std::string written = golden_dir + "/sub/lag.csv";
  EXPECT_EQ(r.expectations[0].measured, "wrote " + AbsolutePath(written) + " (5001 rows)");
  std::ostringstream os;
  PrintDiagramTestResult(r, os);
  EXPECT_NE(os.str().find("PASS  golden lag.csv  wrote " + AbsolutePath(written) + " (5001 rows)\n"),
            std::string::npos)
      << os.str();
  // Byte for byte what `blockflow run` logs.
  LoadedDiagram loaded = LoadDiagram(dir_ + "/lag.yaml", registry_);
  {
    CsvSink sink(dir_ + "/run.csv");
    Simulator sim(*loaded.diagram, loaded.options);
    sim.SetLog(loaded.log_signals, &sink);
    sim.Run();
  }
  EXPECT_EQ(ReadText(written), ReadText(dir_ + "/run.csv"));
  EXPECT_TRUE(RunText(test).passed());
}

TEST_F(DiagramTestTest, AGoldenThatCannotBeWrittenFailsAndTheOldOneStays) {
  const std::string test = "file_format: 1\ndiagram: lag.yaml\nexpect:\n  - golden: lag.golden.csv\n";
  std::ofstream(dir_ + "/lag.golden.csv") << "t,lag.y[0]\n0,0\n";
  DiagramTestOptions update;
  update.update_golden = true;
  DiagramTestResult r;
  {
    FileSizeLimit limit(4096);  // the golden is about 200 kB
    r = RunText(test, update);
  }
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.expectations[0].measured, "could not write " + dir_ + "/lag.golden.csv: File too large");
  EXPECT_EQ(ReadText(dir_ + "/lag.golden.csv"), "t,lag.y[0]\n0,0\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 4)
      << "no temporary file is left";
}

TEST_F(DiagramTestTest, AGoldenOnAFullDeviceIsNotSaidToBeWritten) {
  DiagramTestOptions update;
  update.update_golden = true;
  update.golden_dir = "/dev";
  DiagramTestResult full = RunText("file_format: 1\ndiagram: lag.yaml\nexpect:\n  - golden: /dev/full\n", update);
  EXPECT_FALSE(full.passed());
  EXPECT_EQ(full.expectations[0].measured, "could not write /dev/full: No space left on device");
  std::ostringstream os;
  PrintDiagramTestResult(full, os);
  EXPECT_EQ(os.str().find("wrote"), std::string::npos) << os.str();
}

TEST_F(DiagramTestTest, EscapeXmlMakesAnyTextSafeForXml10) {
  EXPECT_EQ(EscapeXml("a&b<c>d\"e'f"), "a&amp;b&lt;c&gt;d&quot;e&apos;f");
  EXPECT_EQ(EscapeXml("x]]>y"), "x]]&gt;y");
  EXPECT_EQ(EscapeXml("tab\tnew\nret\r."), "tab&#9;new&#10;ret&#13;.");
  // Control characters XML 1.0 forbids, bytes that are not UTF-8, U+FFFE
  // and an encoded surrogate become U+FFFD; UTF-8 stays.
  EXPECT_EQ(EscapeXml(std::string("\x01\x1b[0m\0z", 7)), "\uFFFD\uFFFD[0m\uFFFDz");
  EXPECT_EQ(EscapeXml("\xff\xc3(\xef\xbf\xbe\xed\xa0\x80"), "\uFFFD\uFFFD(\uFFFD\uFFFD");
  EXPECT_EQ(EscapeXml("\xc0\xaf"), "\uFFFD\uFFFD") << "an overlong '/'";
  EXPECT_EQ(EscapeXml("57 \u00b0, \u03c9, \U0001F600"), "57 \u00b0, \u03c9, \U0001F600");
}

TEST_F(DiagramTestTest, JUnitEscapesTheTextOfTheTestFile) {
  DiagramTestResult r = RunText(
      "file_format: 1\nname: \"a \\\"quoted\\\" 'name' <b> & c ]]> \\x01 \\x1b\"\ndiagram: lag.yaml\n"
      "expect:\n  - final: lag.y\n    value: 2\n    tol: 0.01\n");
  ASSERT_EQ(r.name, "a \"quoted\" 'name' <b> & c ]]> \x01 \x1b");
  WriteJUnit({r}, dir_ + "/junit.xml");
  const std::string xml = ReadText(dir_ + "/junit.xml");
  EXPECT_NE(xml.find("<testsuite name=\"a &quot;quoted&quot; &apos;name&apos; &lt;b&gt; &amp; c ]]&gt; \uFFFD \uFFFD\""),
            std::string::npos)
      << xml;
  EXPECT_EQ(xml.find('\x01'), std::string::npos);
  EXPECT_EQ(xml.find('\x1b'), std::string::npos);
}

TEST_F(DiagramTestTest, AJUnitReportThatCannotBeWrittenThrowsAndTheOldOneStays) {
  std::vector<DiagramTestResult> results = {RunDiagramTest(kDir + "lag.test.yaml", registry_)};
  try {
    WriteJUnit(results, "/dev/full");
    FAIL() << "wrote /dev/full";
  } catch (const WriteError& e) {
    EXPECT_STREQ(e.what(), "could not write /dev/full: No space left on device");
  }
  const std::string path = dir_ + "/junit.xml";
  std::ofstream(path) << "<old/>\n";
  {
    FileSizeLimit limit(100);  // the report is about 1.5 kB
    EXPECT_THROW(WriteJUnit(results, path), WriteError);
  }
  EXPECT_EQ(ReadText(path), "<old/>\n");
  WriteJUnit(results, path);
  EXPECT_NE(ReadText(path).find("<testsuites name=\"blockflow\" tests=\"8\" failures=\"0\">"), std::string::npos);
}

TEST_F(DiagramTestTest, AnInterruptedRunIsRecordedAndNoExpectationIsChecked) {
  ClearInterruptAtExit clear;
  RequestInterrupt(SIGINT);
  DiagramTestResult r = RunText("file_format: 1\ndiagram: lag.yaml\nexpect:\n  - bound: lag.y\n    max_abs: 10\n");
  EXPECT_EQ(r.interrupted, SIGINT);
  EXPECT_EQ(r.failure, "interrupted by SIGINT at t = 0 s");
  EXPECT_FALSE(r.passed());
  EXPECT_FALSE(r.bad_input());
  ASSERT_EQ(r.expectations.size(), 1u);
  EXPECT_FALSE(r.expectations[0].passed);
  EXPECT_EQ(r.expectations[0].measured, "not checked");
}

// A block that asks the program to stop (as Ctrl-C does) once t >= at.
class InterruptAt final : public Block {
 public:
  InterruptAt(std::string name, double at, int signal) : Block(std::move(name), "interrupt_at"), signal_(signal) {
    at_ = DeclareParameter("at", {at});
    DeclareOutputPort("y", 1, {});
    DeclareSampleTime(SampleTime::Discrete(0.5));
  }
  void CalcOutput(const BlockContext& c, int, double* y) const override {
    y[0] = 0.0;
    if (c.time() >= c.scalar_parameter(at_)) RequestInterrupt(signal_);
  }

 private:
  int at_;
  int signal_;
};

TEST_F(DiagramTestTest, TestsStopAtTheFirstInterruptedFileAndReportWhatRan) {
  ClearInterruptAtExit clear;
  BlockDescriptor d;
  d.type = "interrupt_at";
  d.summary = "requests SIGTERM once t >= at (a test block)";
  d.params = {{.name = "at",
               .type = ParamType::kReal,
               .unit = "s",
               .required = true,
               .doc = "when"}};
  d.outputs = {{.name = "y", .width = "1", .doc = "0"}};
  registry_.Register(d, [](const BlockArgs& args) -> std::unique_ptr<Block> {
    return std::make_unique<InterruptAt>(args.id(), args.Real("at"), SIGTERM);
  });
  std::ofstream(dir_ + "/stops.yaml") << "file_format: 1\nt_end: 5\nblocks:\n  u: {type: step, time: 0}\n"
                                         "  stop: {type: interrupt_at, at: 1}\nlog: {signals: [u.y], log_dt: 0.1}\n";
  std::ofstream(dir_ + "/a.test.yaml") << "file_format: 1\ndiagram: lag.yaml\nexpect:\n  - bound: lag.y\n    max_abs: 1\n";
  std::ofstream(dir_ + "/b.test.yaml") << "file_format: 1\ndiagram: stops.yaml\nexpect:\n  - final: u.y\n    value: 1\n    tol: 0\n";
  std::ofstream(dir_ + "/c.test.yaml") << "file_format: 1\ndiagram: lag.yaml\nexpect:\n  - final: lag.y\n    value: 1\n    tol: 1\n";
  const std::vector<std::string> files = {dir_ + "/a.test.yaml", dir_ + "/b.test.yaml", dir_ + "/c.test.yaml"};
  std::ostringstream out, err;
  DiagramTestReport report = RunDiagramTests(files, registry_, {}, out, err);
  EXPECT_EQ(report.interrupted, SIGTERM);
  EXPECT_EQ(report.ExitCode(), 143);
  ASSERT_EQ(report.results.size(), 2u) << "c.test.yaml is not run";
  EXPECT_TRUE(report.results[0].passed());
  EXPECT_EQ(report.results[1].failure, "interrupted by SIGTERM at t = 1 s");
  EXPECT_EQ(report.InterruptMessage(),
            "interrupted by SIGTERM at t = 1 s of " + files[1] + "; 1 of 3 test files ran");
  EXPECT_NE(out.str().find("  STOP  interrupted by SIGTERM at t = 1 s; 1 expectations not checked\n"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("\n1 of 3 test files, 1 expectations, 0 failed; interrupted\n"), std::string::npos)
      << out.str();
  EXPECT_EQ(err.str(), "");
  // The JUnit report holds what ran, the interrupted file's expectations skipped.
  const std::string xml = JUnitXml(report.results);
  EXPECT_NE(xml.find("<testsuites name=\"blockflow\" tests=\"2\" failures=\"0\" skipped=\"1\">"), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<skipped message=\"not checked: interrupted by SIGTERM at t = 1 s\"/>"), std::string::npos)
      << xml;
  EXPECT_EQ(xml.find("c.test"), std::string::npos) << xml;

  // A request pending before the first file: nothing runs.
  RequestInterrupt(SIGINT);
  DiagramTestReport none = RunDiagramTests(files, registry_, {}, out, err);
  EXPECT_TRUE(none.results.empty());
  EXPECT_EQ(none.ExitCode(), 130);
  EXPECT_EQ(none.InterruptMessage(), "interrupted by SIGINT; 0 of 3 test files ran");
}

TEST_F(DiagramTestTest, TheInputsOfATestAreItsFileDiagramOverlaysAndGoldens) {
  std::ofstream(dir_ + "/over.params.yaml") << "file_format: 1\n";
  std::ofstream(dir_ + "/case.test.yaml") << "file_format: 1\ndiagram: lag.yaml\nparams: [over.params.yaml]\n"
                                             "expect:\n  - golden: g.csv\n";
  EXPECT_EQ(DiagramTestInputs(dir_ + "/case.test.yaml"),
            (std::vector<std::string>{dir_ + "/case.test.yaml", dir_ + "/lag.yaml", dir_ + "/over.params.yaml",
                                      dir_ + "/g.csv"}));
  EXPECT_EQ(DiagramTestInputs(kDir + "bad_field.test.yaml"), std::vector<std::string>{kDir + "bad_field.test.yaml"});
}

}  // namespace
}  // namespace blockflow
