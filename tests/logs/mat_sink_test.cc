// MAT logs written by MatSink read back through matio's own reader
// (Mat_VarRead), v7.3 and v5.
#include "blockflow/engine/logs/mat_sink.h"

#include <gtest/gtest.h>
#include <matio.h>

#include <filesystem>

#include "blockflow/engine/files.h"
#include "readback.h"

namespace blockflow {
namespace {

using testing::Entries;
using testing::FreshDirectory;
using testing::HardDoubles;
using testing::SameDoubles;
using testing::MatFile;
using testing::Var;
using testing::Doubles;
using testing::Text;
using testing::Field;

class MatSinkTest : public ::testing::TestWithParam<MatSink::Version> {};

// Rows of a 3-wide and a 1-wide signal made of the hard doubles.
void RecordHardRows(LogSink& sink, std::vector<double>& times, std::vector<std::vector<double>>& columns) {
  const std::vector<double> hard = HardDoubles();
  sink.Begin({"plant.angles[0]", "plant.angles[1]", "plant.angles[2]", "ctrl.u[0]"});
  columns.assign(4, {});
  for (size_t r = 0; r < 50; ++r) {
    const double row[4] = {hard[r % hard.size()], hard[(r + 3) % hard.size()], static_cast<double>(r) * 0.1,
                           -hard[(r + 7) % hard.size()]};
    times.push_back(r == 0 ? -0.0 : hard[(r + 5) % hard.size()]);
    for (int c = 0; c < 4; ++c) columns[c].push_back(row[c]);
    sink.Record(times.back(), row, 4);
  }
}

TEST_P(MatSinkTest, EverySignalReadsBackBitForBit) {
  const std::string dir = FreshDirectory("mat_round_trip");
  const std::string path = dir + "/run.mat";
  LogMetadata meta;
  meta.diagram_name = "servo";
  meta.diagram_file = "servo.yaml";
  meta.diagram_yaml = "file_format: 1\n";
  meta.column_units = {{"plant.angles[0]", "rad"}};
  std::vector<double> times;
  std::vector<std::vector<double>> columns;
  {
    MatSink sink(path, GetParam(), meta);
    RecordHardRows(sink, times, columns);
    sink.Finish("");
  }
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"run.mat"});  // no temporary file is left
  MatFile file(path);
  ASSERT_NE(file.mat, nullptr);
  EXPECT_EQ(Mat_GetVersion(file.mat), GetParam() == MatSink::Version::kMat73 ? MAT_FT_MAT73 : MAT_FT_MAT5);
  Var angles(Mat_VarRead(file.mat, "plant_angles"));
  ASSERT_NE(angles.var, nullptr);
  ASSERT_EQ(angles.var->class_type, MAT_C_STRUCT);
  size_t rows = 0, cols = 0;
  EXPECT_TRUE(SameDoubles(times, Doubles(Field(angles.var, "time"), &rows, &cols)));
  EXPECT_EQ(rows, 50u);
  EXPECT_EQ(cols, 1u);
  std::vector<double> want = columns[0];
  want.insert(want.end(), columns[1].begin(), columns[1].end());
  want.insert(want.end(), columns[2].begin(), columns[2].end());
  EXPECT_TRUE(SameDoubles(want, Doubles(Field(angles.var, "values"), &rows, &cols)));
  EXPECT_EQ(rows, 50u);
  EXPECT_EQ(cols, 3u);
  EXPECT_EQ(Text(Field(angles.var, "name")), "plant.angles");
  EXPECT_EQ(Text(Field(angles.var, "unit")), "rad");
  Var u(Mat_VarRead(file.mat, "ctrl_u"));
  ASSERT_NE(u.var, nullptr);
  EXPECT_TRUE(SameDoubles(columns[3], Doubles(Field(u.var, "values"))));
  EXPECT_EQ(Mat_VarGetStructFieldByName(u.var, "unit", 0), nullptr);  // no unit known
  Var run(Mat_VarRead(file.mat, "blockflow_run"));
  ASSERT_NE(run.var, nullptr);
  EXPECT_EQ(Text(Field(run.var, "name")), "servo");
  EXPECT_EQ(Text(Field(run.var, "file")), "servo.yaml");
  EXPECT_EQ(Text(Field(run.var, "yaml")), "file_format: 1\n");
  EXPECT_EQ(Text(Field(run.var, "stopped")), "");
}

TEST_P(MatSinkTest, AFailedRunKeepsEveryRowAndSaysWhy) {
  const std::string dir = FreshDirectory("mat_failed");
  const std::string path = dir + "/run.mat";
  {
    MatSink sink(path, GetParam(), {});
    sink.Begin({"x.y[0]"});
    for (int r = 0; r < 7; ++r) {
      const double v = r * 2.0;
      sink.Record(r * 0.5, &v, 1);
    }
    sink.Finish("simulation failed at t = 3.5 s in block 'x': output 'y[0]' is NaN");
  }
  MatFile file(path);
  ASSERT_NE(file.mat, nullptr);
  Var y(Mat_VarRead(file.mat, "x_y"));
  ASSERT_NE(y.var, nullptr);
  EXPECT_TRUE(SameDoubles({0, 0.5, 1, 1.5, 2, 2.5, 3}, Doubles(Field(y.var, "time"))));
  EXPECT_TRUE(SameDoubles({0, 2, 4, 6, 8, 10, 12}, Doubles(Field(y.var, "values"))));
  Var run(Mat_VarRead(file.mat, "blockflow_run"));
  EXPECT_EQ(Text(Field(run.var, "stopped")), "simulation failed at t = 3.5 s in block 'x': output 'y[0]' is NaN");
}

TEST_P(MatSinkTest, HostileColumnNamesGiveDistinctValidVariables) {
  const std::string dir = FreshDirectory("mat_hostile");
  const std::string path = dir + "/run.mat";
  const std::vector<std::string> columns = {"a-b.c d[0]", "a b.c-d[0]", "\xCE\xB8.y[0]", std::string(80, 'q') + "[0]",
                                            "blockflow.run[0]"};
  {
    MatSink sink(path, GetParam(), {});
    sink.Begin(columns);
    const double row[5] = {1, 2, 3, 4, 5};
    sink.Record(0.0, row, 5);
    sink.Finish("");
  }
  MatFile file(path);
  ASSERT_NE(file.mat, nullptr);
  const std::vector<std::pair<std::string, double>> want = {
      {"a_b_c_d", 1}, {"a_b_c_d_2", 2}, {"x_y", 3}, {std::string(63, 'q'), 4}, {"blockflow_run_2", 5}};
  for (const auto& [name, value] : want) {
    Var v(Mat_VarRead(file.mat, name.c_str()));
    ASSERT_NE(v.var, nullptr) << name;
    EXPECT_TRUE(SameDoubles({value}, Doubles(Field(v.var, "values")))) << name;
  }
  Var theta(Mat_VarRead(file.mat, "x_y"));
  EXPECT_EQ(Field(theta.var, "name")->dims[1], 3u);  // "θ.y": three UTF-16 units
}

TEST_P(MatSinkTest, ARunWithNoRowsGivesEmptyMatrices) {
  const std::string dir = FreshDirectory("mat_empty");
  const std::string path = dir + "/run.mat";
  {
    MatSink sink(path, GetParam(), {});
    sink.Begin({"x.y[0]", "x.y[1]"});
    sink.Finish("stopped before the first row");
  }
  MatFile file(path);
  ASSERT_NE(file.mat, nullptr);
  Var y(Mat_VarRead(file.mat, "x_y"));
  ASSERT_NE(y.var, nullptr);
  size_t rows = 9, cols = 9;
  EXPECT_TRUE(Doubles(Field(y.var, "values"), &rows, &cols).empty());
  EXPECT_EQ(rows, 0u);
  EXPECT_EQ(cols, 2u);
}

TEST_P(MatSinkTest, ADirectoryNamedAsTheFileIsAWriteError) {
  const std::string dir = FreshDirectory("mat_directory");
  std::filesystem::create_directory(dir + "/run.mat");
  EXPECT_THROW(MatSink(dir + "/run.mat", GetParam(), {}), WriteError);
  EXPECT_THROW(MatSink(dir + "/absent/run.mat", GetParam(), {}), WriteError);
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"run.mat"});
}

TEST_P(MatSinkTest, ASinkDestroyedUnfinishedLeavesTheOldFileAndNoTemporary) {
  const std::string dir = FreshDirectory("mat_unfinished");
  const std::string path = dir + "/run.mat";
  WriteFileAtomically(path, "old");
  {
    MatSink sink(path, GetParam(), {});
    sink.Begin({"x.y[0]"});
    const double v = 1;
    sink.Record(0, &v, 1);
  }
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"run.mat"});
  EXPECT_EQ(ReadRegularFile(path, 100).text, "old");
}

INSTANTIATE_TEST_SUITE_P(Versions, MatSinkTest, ::testing::Values(MatSink::Version::kMat73, MatSink::Version::kMat5),
                         [](const auto& info) { return info.param == MatSink::Version::kMat73 ? "v73" : "v5"; });

}  // namespace
}  // namespace blockflow
