// `blockflow run --out` in CSV, MAT (v7.3, v5) and HDF5: the same numbers in
// every format, bit for bit, read back through matio and HDF5 and, for the
// CSV, parsed with strtod (17 significant digits round-trip a double);
// after a failure mid-run, every row up to it and the reason.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"
#include "readback.h"

namespace blockflow {
namespace {

using namespace testing;

// A CSV log: its columns (after "t"), rows of numbers, its "# stopped:" line.
struct Csv {
  std::vector<std::string> columns;
  std::vector<double> t;
  std::vector<std::vector<double>> values;  // by column
  std::string stopped;
};

Csv ParseCsv(const std::string& path) {
  Csv csv;
  std::istringstream in(ReadRegularFile(path, size_t{1} << 28).text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.rfind("# stopped: ", 0) == 0) csv.stopped = line.substr(11);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    if (header) {
      csv.columns.assign(fields.begin() + 1, fields.end());
      csv.values.assign(csv.columns.size(), {});
      header = false;
      continue;
    }
    EXPECT_EQ(fields.size(), csv.columns.size() + 1) << line;
    csv.t.push_back(std::strtod(fields[0].c_str(), nullptr));
    for (size_t c = 1; c < fields.size() && c <= csv.columns.size(); ++c)
      csv.values[c - 1].push_back(std::strtod(fields[c].c_str(), nullptr));
  }
  return csv;
}

// Runs `blockflow run DIAGRAM --out OUT [extra...]`; its exit code.
int RunBlockflow(const std::string& diagram, const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {BLOCKFLOW_CLI, "run", diagram, "--out", out, "--quiet"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return RunProgram(argv).exit_code;
}

// The CSV's columns of one signal ("angle.y"), row after row.
std::vector<double> RowMajor(const Csv& csv, const std::string& signal) {
  std::vector<size_t> cols;
  for (size_t c = 0; c < csv.columns.size(); ++c)
    if (csv.columns[c].rfind(signal + "[", 0) == 0) cols.push_back(c);
  std::vector<double> out;
  for (size_t r = 0; r < csv.t.size(); ++r)
    for (size_t c : cols) out.push_back(csv.values[c][r]);
  return out;
}

// The same, column after column (as MATLAB keeps a matrix).
std::vector<double> ColumnMajor(const Csv& csv, const std::string& signal) {
  std::vector<double> out;
  for (size_t c = 0; c < csv.columns.size(); ++c)
    if (csv.columns[c].rfind(signal + "[", 0) == 0) out.insert(out.end(), csv.values[c].begin(), csv.values[c].end());
  return out;
}

// The signals of the CSV's columns, "angle.y" of "angle.y[0]".
std::vector<std::string> Signals(const Csv& csv) {
  std::vector<std::string> names;
  for (const std::string& c : csv.columns) {
    const std::string s = c.substr(0, c.rfind('['));
    if (names.empty() || names.back() != s) names.push_back(s);
  }
  return names;
}

std::string MatName(std::string s) {
  for (char& c : s)
    if (c == '.') c = '_';
  return s;
}

// Checks the .h5 and .mat files against the CSV, bit for bit.
void ExpectSameAsCsv(const Csv& csv, const std::string& h5, const std::vector<std::string>& mats) {
  ASSERT_FALSE(csv.t.empty());
  File file(h5);
  ASSERT_GE(file.id, 0) << h5;
  EXPECT_TRUE(SameDoubles(csv.t, ReadDataset(file.id, "t")));
  for (const std::string& s : Signals(csv)) EXPECT_TRUE(SameDoubles(RowMajor(csv, s), ReadDataset(file.id, s))) << s;
  for (const std::string& mat : mats) {
    MatFile m(mat);
    ASSERT_NE(m.mat, nullptr) << mat;
    for (const std::string& s : Signals(csv)) {
      Var v(Mat_VarRead(m.mat, MatName(s).c_str()));
      ASSERT_NE(v.var, nullptr) << mat << ": " << s;
      EXPECT_TRUE(SameDoubles(csv.t, Doubles(Field(v.var, "time")))) << mat << ": " << s;
      EXPECT_TRUE(SameDoubles(ColumnMajor(csv, s), Doubles(Field(v.var, "values")))) << mat << ": " << s;
    }
  }
}

TEST(CliFormatsTest, ARunGivesTheSameNumbersInEveryFormat) {
  const std::string dir = FreshDirectory("cli_formats");
  const std::string diagram = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/fig3_smc_leso.yaml";
  ASSERT_EQ(RunBlockflow(diagram, dir + "/run.csv"), 0);
  ASSERT_EQ(RunBlockflow(diagram, dir + "/run.mat"), 0);
  ASSERT_EQ(RunBlockflow(diagram, dir + "/run5.mat", {"--format", "mat5"}), 0);
  ASSERT_EQ(RunBlockflow(diagram, dir + "/run.h5"), 0);
  ASSERT_EQ(RunBlockflow(diagram, dir + "/run.data", {"--format", "h5"}), 0);
  const Csv csv = ParseCsv(dir + "/run.csv");
  EXPECT_GT(csv.t.size(), 100u);
  ExpectSameAsCsv(csv, dir + "/run.h5", {dir + "/run.mat", dir + "/run5.mat"});
  ExpectSameAsCsv(csv, dir + "/run.data", {});
  File file(dir + "/run.h5");
  EXPECT_EQ(ReadStringAttribute(file.id, "/", "diagram_file"), diagram);
  EXPECT_EQ(ReadStringAttribute(file.id, "/", "diagram_yaml"), ReadRegularFile(diagram, size_t{1} << 24).text);
  EXPECT_EQ(ReadStringAttribute(file.id, "/", "stopped"), "<absent>");
  EXPECT_EQ(Entries(dir).size(), 5u);  // no temporary file is left
}

TEST(CliFormatsTest, AFailedRunLeavesEveryRowUpToTheFailureInEveryFormat) {
  const std::string dir = FreshDirectory("cli_failed");
  const std::string diagram = std::string(BLOCKFLOW_SOURCE_DIR) + "/tests/failing_runs/diverging_servo.yaml";
  ASSERT_EQ(RunBlockflow(diagram, dir + "/run.csv"), 1);
  ASSERT_EQ(RunBlockflow(diagram, dir + "/run.mat"), 1);
  ASSERT_EQ(RunBlockflow(diagram, dir + "/run5.mat", {"--format", "mat5"}), 1);
  ASSERT_EQ(RunBlockflow(diagram, dir + "/run.h5"), 1);
  const Csv csv = ParseCsv(dir + "/run.csv");
  // The rows before the failure at about 5.4 s, every 20 ms from 0.
  ASSERT_FALSE(csv.stopped.empty());
  EXPECT_GT(csv.t.size(), 200u);
  EXPECT_LT(csv.t.back(), 5.5);
  ExpectSameAsCsv(csv, dir + "/run.h5", {dir + "/run.mat", dir + "/run5.mat"});
  File file(dir + "/run.h5");
  EXPECT_EQ(ReadStringAttribute(file.id, "/", "stopped"), csv.stopped);
  MatFile mat(dir + "/run5.mat");
  Var run(Mat_VarRead(mat.mat, "blockflow_run"));
  ASSERT_NE(run.var, nullptr);
  EXPECT_EQ(Text(Field(run.var, "stopped")), csv.stopped);
}

TEST(CliFormatsTest, UnknownFormatsAndUnwritableFilesAreErrors) {
  const std::string dir = FreshDirectory("cli_errors");
  const std::string diagram = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/mixed_rate_servo.yaml";
  EXPECT_EQ(RunBlockflow(diagram, dir + "/run.xlsx"), 2);
  EXPECT_EQ(RunBlockflow(diagram, dir + "/run.csv", {"--format", "parquet"}), 2);
  std::filesystem::create_directory(dir + "/taken.h5");
  std::filesystem::create_directory(dir + "/taken.mat");
  EXPECT_EQ(RunBlockflow(diagram, dir + "/taken.h5"), 1);
  EXPECT_EQ(RunBlockflow(diagram, dir + "/taken.mat"), 1);
  // The diagram itself is refused as the output, in any format.
  EXPECT_EQ(RunBlockflow(diagram, diagram, {"--format", "h5"}), 1);
  EXPECT_EQ(Entries(dir).size(), 2u);
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/taken.h5"));
}

}  // namespace
}  // namespace blockflow
