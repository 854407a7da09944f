// `blockflow sweep --out S.h5|S.mat` and `--save-runs DIR --format F`: the
// summary's columns hold the CSV summary's numbers bit for bit (NaN for a
// failed run's metrics) and the status of each run; each saved run is the
// log a `blockflow run` would write.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"
#include "readback.h"

namespace blockflow {
namespace {

using namespace testing;

// A CSV summary: its numeric columns by name, and the status of each row.
struct Summary {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::vector<std::string> status;
};

Summary ParseSummary(const std::string& path) {
  Summary s;
  std::istringstream in(ReadRegularFile(path, size_t{1} << 24).text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    // The status is the last field, quoted; the numbers come before it.
    const size_t quote = header ? line.rfind(",status") : line.find(",\"");
    std::istringstream row(line.substr(0, quote));
    std::vector<std::string> fields;
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    if (header) {
      s.names = fields;
      s.columns.assign(fields.size(), {});
      header = false;
      continue;
    }
    s.status.push_back(line.substr(quote + 2, line.size() - quote - 3));
    for (size_t c = 0; c < fields.size() && c < s.columns.size(); ++c)
      s.columns[c].push_back(std::strtod(fields[c].c_str(), nullptr));
  }
  return s;
}

// A 1-D dataset of variable-length strings.
std::vector<std::string> ReadStrings(hid_t file, const char* name) {
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  if (set < 0) return {"<absent>"};
  const hid_t space = H5Dget_space(set);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<char*> texts(n, nullptr);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  std::vector<std::string> out;
  if (n && H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()) >= 0)
    for (char* t : texts) out.push_back(t ? t : "");
  if (n) H5Dvlen_reclaim(type, space, H5P_DEFAULT, texts.data());
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(set);
  return out;
}

int Sweep(const std::string& file, const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {BLOCKFLOW_CLI, "sweep", file, "--out", out, "-q", "--threads", "2"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return RunProgram(argv).exit_code;
}

std::string Study(const std::string& name) { return std::string(BLOCKFLOW_TEST_DATA) + "/study/" + name; }

// Checks the .h5 and .mat summaries against the CSV one.
void ExpectSameSummary(const std::string& dir) {
  const Summary csv = ParseSummary(dir + "/s.csv");
  ASSERT_FALSE(csv.status.empty());
  File h5(dir + "/s.h5");
  ASSERT_GE(h5.id, 0);
  MatFile mat(dir + "/s.mat");
  ASSERT_NE(mat.mat, nullptr);
  for (size_t c = 0; c < csv.names.size(); ++c) {
    EXPECT_TRUE(SameDoubles(csv.columns[c], ReadDataset(h5.id, csv.names[c]))) << csv.names[c];
    std::string name = csv.names[c];
    for (char& ch : name)
      if (ch == '.') ch = '_';
    Var v(Mat_VarRead(mat.mat, name.c_str()));
    ASSERT_NE(v.var, nullptr) << name;
    EXPECT_TRUE(SameDoubles(csv.columns[c], Doubles(v.var))) << name;
  }
  EXPECT_EQ(ReadStrings(h5.id, "status"), csv.status);
  Var status(Mat_VarRead(mat.mat, "status"));
  ASSERT_NE(status.var, nullptr);
  ASSERT_EQ(status.var->class_type, MAT_C_CELL);
  ASSERT_EQ(status.var->dims[0], csv.status.size());
  for (size_t r = 0; r < csv.status.size(); ++r)
    EXPECT_EQ(Text(Mat_VarGetCell(status.var, static_cast<int>(r))), csv.status[r]);
}

TEST(SweepFormatsTest, SummariesHoldTheCsvNumbersBitForBit) {
  const std::string dir = FreshDirectory("sweep_formats");
  for (const char* out : {"/s.csv", "/s.h5", "/s.mat"}) ASSERT_EQ(Sweep(Study("grid.sweep.yaml"), dir + out), 0) << out;
  ExpectSameSummary(dir);
}

TEST(SweepFormatsTest, FailedRunsAreNaNWithTheirStatus) {
  const std::string dir = FreshDirectory("sweep_failed_formats");
  for (const char* out : {"/s.csv", "/s.h5", "/s.mat"}) Sweep(Study("all_fail.sweep.yaml"), dir + out);
  const Summary csv = ParseSummary(dir + "/s.csv");
  ASSERT_EQ(csv.status.size(), 2u);
  EXPECT_EQ(csv.status[0].rfind("failed: ", 0), 0u) << csv.status[0];
  EXPECT_TRUE(std::isnan(csv.columns.back()[0]));
  ExpectSameSummary(dir);
}

TEST(SweepFormatsTest, SavedRunsAreWrittenInTheFormatAsked) {
  const std::string dir = FreshDirectory("sweep_saved_formats");
  ASSERT_EQ(Sweep(Study("grid.sweep.yaml"), dir + "/s.csv", {"--save-runs", dir + "/csv"}), 0);
  ASSERT_EQ(Sweep(Study("grid.sweep.yaml"), dir + "/s5.csv", {"--save-runs", dir + "/mat5", "--format", "mat5"}), 0);
  // The summary's format is the runs' when --format is not given.
  ASSERT_EQ(Sweep(Study("grid.sweep.yaml"), dir + "/s.h5", {"--save-runs", dir + "/h5"}), 0);
  EXPECT_EQ(Entries(dir + "/mat5").size(), 12u);
  EXPECT_EQ(Entries(dir + "/h5").size(), 12u);
  // Run 5's x.y in all three, against the CSV parsed with strtod.
  std::istringstream in(ReadRegularFile(dir + "/csv/run_5.csv", size_t{1} << 24).text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::istringstream h(line);
  for (std::string f; std::getline(h, f, ',');) header.push_back(f);
  const size_t col = std::find(header.begin(), header.end(), "x.y[0]") - header.begin();
  ASSERT_LT(col, header.size());
  std::vector<double> t, y;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    t.push_back(std::strtod(fields[0].c_str(), nullptr));
    y.push_back(std::strtod(fields[col].c_str(), nullptr));
  }
  ASSERT_GT(t.size(), 10u);
  File h5(dir + "/h5/run_5.h5");
  EXPECT_TRUE(SameDoubles(t, ReadDataset(h5.id, "t")));
  EXPECT_TRUE(SameDoubles(y, ReadDataset(h5.id, "x.y")));
  MatFile mat(dir + "/mat5/run_5.mat");
  ASSERT_NE(mat.mat, nullptr);
  EXPECT_EQ(Mat_GetVersion(mat.mat), MAT_FT_MAT5);
  Var x(Mat_VarRead(mat.mat, "x_y"));
  ASSERT_NE(x.var, nullptr);
  EXPECT_TRUE(SameDoubles(t, Doubles(Field(x.var, "time"))));
  EXPECT_TRUE(SameDoubles(y, Doubles(Field(x.var, "values"))));
}

TEST(SweepFormatsTest, AMatSummaryTakesTheMatVersionOfFormat) {
  const std::string dir = FreshDirectory("sweep_mat5_summary");
  ASSERT_EQ(Sweep(Study("grid.sweep.yaml"), dir + "/s5.mat", {"--format", "mat5"}), 0);
  ASSERT_EQ(Sweep(Study("grid.sweep.yaml"), dir + "/s73.mat"), 0);
  MatFile v5(dir + "/s5.mat");
  MatFile v73(dir + "/s73.mat");
  ASSERT_NE(v5.mat, nullptr);
  ASSERT_NE(v73.mat, nullptr);
  EXPECT_EQ(Mat_GetVersion(v5.mat), MAT_FT_MAT5);
  EXPECT_EQ(Mat_GetVersion(v73.mat), MAT_FT_MAT73);
  Var a(Mat_VarRead(v5.mat, "itae"));
  Var b(Mat_VarRead(v73.mat, "itae"));
  ASSERT_NE(a.var, nullptr);
  ASSERT_NE(b.var, nullptr);
  EXPECT_TRUE(SameDoubles(Doubles(b.var), Doubles(a.var)));
}

}  // namespace
}  // namespace blockflow
