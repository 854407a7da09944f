#include "blockflow/engine/study/metrics.h"

#include "blockflow/engine/log_sink.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

namespace blockflow {
namespace {

TEST(MetricsTest, StatsOfAHandComputedSignal) {
  // Window [1, 3] holds 2, 4, -1: mean 5/3, RMS sqrt(21/3).
  std::vector<double> t = {0, 1, 2, 3, 4}, e = {100, 2, 4, -1, 100};
  ErrorStats s = WindowStats(t, e, 1, 3);
  EXPECT_EQ(s.samples, 3u);
  EXPECT_DOUBLE_EQ(s.ame, 5.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(7.0));
  const double var = ((2 - 5. / 3) * (2 - 5. / 3) + (4 - 5. / 3) * (4 - 5. / 3) +
                      (-1 - 5. / 3) * (-1 - 5. / 3)) / 3;
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(var));
}

TEST(MetricsTest, RmsSquaredIsAmeSquaredPlusStdSquared) {
  std::vector<double> t, e;
  for (int i = 0; i < 1000; ++i) {
    t.push_back(i * 0.01);
    e.push_back(0.3 + std::sin(i * 0.37) * 0.1 - 0.02 * std::cos(i * 1.3));
  }
  ErrorStats s = WindowStats(t, e, 2.0, 8.0);
  EXPECT_NEAR(s.rms * s.rms, s.ame * s.ame + s.std * s.std, 1e-14);
  EXPECT_THROW(WindowStats(t, e, 20, 30), std::invalid_argument);
}

TEST(MetricsTest, MeanAbsChangeOfASquareWaveIsItsJumpOverThePeriodsCounted) {
  // A +-1 square wave sampled at 0.02 s, flipping every sample: each step
  // changes it by 2. Extra samples between hits (events, logged at
  // t = k * 0.02 + 0.007, holding the value) count only without a period.
  std::vector<double> t, y;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(k * 0.02);
    y.push_back(k % 2 ? 1.0 : -1.0);
    if (k % 10 == 5) {
      t.push_back(k * 0.02 + 0.007);
      y.push_back(y.back());
    }
  }
  EXPECT_DOUBLE_EQ(MeanAbsChange(t, y, 0, 2, 0.02), 2.0);
  // Without the period: 100 changes of 2 and 10 of 0 over 110 pairs.
  EXPECT_DOUBLE_EQ(MeanAbsChange(t, y, 0, 2), 200.0 / 110.0);
  // The window [0.5, 1] holds hits 25..50: 25 changes.
  EXPECT_DOUBLE_EQ(MeanAbsChange(t, y, 0.5, 1.0, 0.02), 2.0);
  // A smooth signal: the sum of |dy| is its total variation, for sin on
  // [0, 10] 1 + 2 + 2 + (1 - sin 10), over 1000 pairs.
  std::vector<double> ts, ys;
  for (int k = 0; k <= 1000; ++k) {
    ts.push_back(k * 0.01);
    ys.push_back(std::sin(k * 0.01));
  }
  EXPECT_NEAR(MeanAbsChange(ts, ys, 0, 10), (6.0 - std::sin(10.0)) / 1000.0, 1e-7);
  EXPECT_THROW(MeanAbsChange(t, y, 5, 6), std::invalid_argument);
  EXPECT_THROW(MeanAbsChange(t, y, 0, 2, -1), std::invalid_argument);
}

TEST(MetricsTest, ReadsTheCsvThatRunWrites) {
  const std::string path = ::testing::TempDir() + "/m.csv";
  {
    std::ofstream out(path);
    out << "t,a.y[0],a.y[1]\n0,1,2\n0.5,3,4.25\n# stopped: because\n";
  }
  CsvTable t = ReadCsv(path);
  ASSERT_EQ(t.columns.size(), 3u);
  EXPECT_EQ(t.Find("a.y[1]"), 2);
  EXPECT_EQ(t.data[2][1], 4.25);
  EXPECT_EQ(t.comment, " stopped: because");
  {
    std::ofstream out(path);
    out << "t,a\n0,x\n";
  }
  EXPECT_THROW(ReadCsv(path), std::runtime_error);
}

TEST(MetricsTest, TheLabelsACsvSinkWritesAreReadBackByColumn) {
  const std::string path = ::testing::TempDir() + "/labels.csv";
  {
    CsvSink sink(path);
    sink.SetLabels({{"a.y[1]", "pitch"}, {"a.y[0]", "roll"}, {"gone.y[0]", "not a column"}});
    sink.Begin({"a.y[0]", "a.y[1]", "b.y[0]"});
    const double row[] = {1, 2, 3};
    sink.Record(0, row, 3);
    sink.Finish("");
  }
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "# labels: a.y[0]=roll,a.y[1]=pitch");
  CsvTable t = ReadCsv(path);
  const std::map<std::string, std::string> expected{{"a.y[0]", "roll"}, {"a.y[1]", "pitch"}};
  EXPECT_EQ(t.labels, expected);
  EXPECT_EQ(t.comment, "");  // the labels line is not a comment to report
  EXPECT_EQ(t.data[3][0], 3.0);
  // A part without '=' is not a label.
  {
    std::ofstream out(path);
    out << "# labels: a.y[0]=roll,junk,=x,a.y[1]=\nt,a.y[0],a.y[1]\n0,1,2\n";
  }
  const std::map<std::string, std::string> read{{"a.y[0]", "roll"}, {"a.y[1]", ""}};
  EXPECT_EQ(ReadCsv(path).labels, read);
}

}  // namespace
}  // namespace blockflow
