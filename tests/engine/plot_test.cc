#include "blockflow/engine/tools/plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/study/metrics.h"

namespace blockflow {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!HaveGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
    dir_ = fs::temp_directory_path() / ("plot_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    csv_ = (dir_ / "run.csv").string();
    std::ofstream out(csv_);
    out << "t,a[0],a[1],b\n";
    for (int i = 0; i <= 50; ++i) out << i * 0.1 << ',' << i << ',' << -i << ',' << i * i << '\n';
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  std::string csv_;
};

TEST_F(PlotTest, StacksOnePanelPerEntryWithItsOwnLabels) {
  PlotRequest r;
  r.csv = {csv_};
  r.panels = {{{"a"}, "first panel", {}}, {{"b"}, "second panel", {}}};
  r.xlabel = "cycle";
  r.out = (dir_ / "fig.svg").string();
  Plot(r);
  const std::string svg = ReadAll(r.out);
  EXPECT_EQ(Count(svg, "first panel"), 1u);
  EXPECT_EQ(Count(svg, "second panel"), 1u);
  EXPECT_EQ(Count(svg, ">cycle<"), 1u) << "the shared axis is labelled once";
  EXPECT_EQ(Count(svg, "t (s)"), 0u);
  // Every column of port a in the first panel, b in the second: three series.
  EXPECT_NE(svg.find("a[0]"), std::string::npos);
  EXPECT_NE(svg.find("a[1]"), std::string::npos);
  EXPECT_NE(svg.find(">b<"), std::string::npos);
}

TEST_F(PlotTest, OnePanelByDefaultAndPngByExtension) {
  PlotRequest r;
  r.csv = {csv_};
  r.signals = {"b"};
  r.out = (dir_ / "fig.png").string();
  Plot(r);
  const std::string png = ReadAll(r.out);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST_F(PlotTest, AnUnknownColumnIsAnInputErrorWithASuggestion) {
  PlotRequest r;
  r.csv = {csv_};
  r.panels = {{{"a"}, "", {}}, {{"bb"}, "", {}}};
  r.out = (dir_ / "fig.svg").string();
  try {
    Plot(r);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'b'"), std::string::npos) << e.what();
  }
}


// The script gnuplot is given, from tables read like any run's log: no
// gnuplot needed.
class PlotScriptTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("plot_script_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    // held: a 1 Hz discrete output in a 10 Hz log; angle: continuous, three
    // channels, two of them equal (on top of each other); ref: a step.
    std::ofstream out(dir_ / "run.csv");
    out << "t,held.y[0],angle.y[0],angle.y[1],angle.y[2],ref.y[0]\n";
    for (int i = 0; i <= 40; ++i) {
      const double t = i * 0.1;
      out << t << ',' << static_cast<int>(t) << ',' << t * t << ',' << t * t << ',' << 0.001 + t << ','
          << (t < 1 ? 0 : 1) << '\n';
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The script for `r` (its csv: this run, or as given).
  std::string Script(PlotRequest r) {
    if (r.csv.empty()) r.csv = {(dir_ / "run.csv").string()};
    std::vector<CsvTable> tables;
    for (const std::string& csv : r.csv) tables.push_back(ReadCsv(csv));
    return PlotScript(r, PlotFigureOf(r, tables), "svg", "/fig.svg", "/data");
  }
  // The lines of `script` that start with `start`.
  static std::vector<std::string> LinesStarting(const std::string& script, const std::string& start) {
    std::vector<std::string> lines;
    std::istringstream in(script);
    for (std::string line; std::getline(in, line);)
      if (line.rfind(start, 0) == 0) lines.push_back(line);
    return lines;
  }
  // The plot clauses of the first plot command, split at ", \"".
  static std::vector<std::string> Clauses(const std::string& script) {
    std::vector<std::string> plots = LinesStarting(script, "plot ");
    std::vector<std::string> clauses;
    if (plots.empty()) return clauses;
    const std::string& line = plots[0];
    for (size_t at = 5, next; at < line.size(); at = next + 2) {
      next = line.find(", \"", at);
      if (next == std::string::npos) next = line.size();
      clauses.push_back(line.substr(at, next - at));
    }
    return clauses;
  }

  fs::path dir_;
};

TEST(HeldBetweenRows, IsTrueOfAValueThatChangesOnlyBetweenHolds) {
  EXPECT_TRUE(HeldBetweenRows({0, 0, 1, 1, 1, 2, 2}));
  EXPECT_TRUE(HeldBetweenRows({0, 0, 0, 1}));  // a step
  EXPECT_FALSE(HeldBetweenRows({0, 1, 2, 3}));  // changes on every row
  EXPECT_FALSE(HeldBetweenRows({0, 0, 0, 1, 2, 3}));  // still, then moving: continuous
  EXPECT_FALSE(HeldBetweenRows({5, 5, 5}));  // never changes
  EXPECT_FALSE(HeldBetweenRows({}));
}

TEST_F(PlotScriptTest, AHeldColumnIsDrawnAsStepsAndAContinuousOneAsLines) {
  PlotRequest r;
  r.signals = {"held.y", "angle.y[0]"};
  const std::vector<std::string> clauses = Clauses(Script(r));
  ASSERT_EQ(clauses.size(), 2u);
  EXPECT_NE(clauses[0].find(" with steps "), std::string::npos) << clauses[0];
  EXPECT_NE(clauses[1].find(" with lines "), std::string::npos) << clauses[1];
}

TEST_F(PlotScriptTest, StepsDrawsASignalAsStepsWhateverItsRows) {
  PlotRequest r;
  r.signals = {"angle.y[0]"};
  r.steps = {"angle.y"};
  const std::vector<std::string> clauses = Clauses(Script(r));
  ASSERT_EQ(clauses.size(), 1u);
  EXPECT_NE(clauses[0].find(" with steps "), std::string::npos) << clauses[0];
  r.steps = {"angle.z"};
  EXPECT_THROW(Script(r), InputError);
}

TEST_F(PlotScriptTest, EveryLineOfAPanelHasItsOwnDashTypeAndColour) {
  PlotRequest r;
  r.signals = {"angle.y"};
  const std::vector<std::string> clauses = Clauses(Script(r));
  ASSERT_EQ(clauses.size(), 3u);
  EXPECT_NE(clauses[0].find(" dt 1 lc 1 "), std::string::npos) << clauses[0];
  EXPECT_NE(clauses[1].find(" dt 3 lc 2 "), std::string::npos) << clauses[1];
  EXPECT_NE(clauses[2].find(" dt 4 lc 3 "), std::string::npos) << clauses[2];
}

TEST_F(PlotScriptTest, TheLabelsOfTheLogNameItsLinesUnlessTheLegendDoes) {
  const fs::path labelled = dir_ / "labelled.csv";
  {
    std::ifstream in(dir_ / "run.csv");
    std::ofstream out(labelled);
    out << "# labels: angle.y[0]=roll,angle.y[2]=yaw \"`touch x`\",ref.y[0]=demand\n" << in.rdbuf();
  }
  PlotRequest r;
  r.csv = {labelled.string()};
  r.signals = {"angle.y"};
  r.references = {"ref.y"};
  std::vector<std::string> clauses = Clauses(Script(r));
  ASSERT_EQ(clauses.size(), 4u);
  EXPECT_NE(clauses[0].find(R"x(title "roll" noenhanced)x"), std::string::npos) << clauses[0];
  EXPECT_NE(clauses[1].find(R"x(title "angle.y[1]" noenhanced)x"), std::string::npos) << clauses[1];
  // A label reaches gnuplot as a quoted string, as every text from a file.
  EXPECT_NE(clauses[2].find(R"x(title "yaw \"\140touch x\140\"" noenhanced)x"), std::string::npos) << clauses[2];
  EXPECT_NE(clauses[3].find(R"x(title "demand (reference)" noenhanced)x"), std::string::npos) << clauses[3];
  r.legend = {"a", "b", "c"};
  clauses = Clauses(Script(r));
  EXPECT_NE(clauses[0].find(R"x(title "a" noenhanced)x"), std::string::npos) << clauses[0];
}

TEST_F(PlotScriptTest, TheLegendNamesTheLinesOfEveryRun) {
  PlotRequest r;
  r.csv = {(dir_ / "run.csv").string(), (dir_ / "run.csv").string()};
  r.labels = {"before", "after"};
  r.signals = {"angle.y"};
  r.legend = {"roll", "pitch", "yaw"};
  const std::vector<std::string> clauses = Clauses(Script(r));
  ASSERT_EQ(clauses.size(), 6u);
  EXPECT_NE(clauses[0].find(R"x(title "roll (before)" noenhanced)x"), std::string::npos) << clauses[0];
  EXPECT_NE(clauses[2].find(R"x(title "yaw (before)" noenhanced)x"), std::string::npos) << clauses[2];
  EXPECT_NE(clauses[4].find(R"x(title "pitch (after)" noenhanced)x"), std::string::npos) << clauses[4];
  // The other run: the same colours, thinner, the dashes in turn (the
  // fifth line of the panel is solid again).
  EXPECT_NE(clauses[4].find(" lw 1 dt 1 lc 2 "), std::string::npos) << clauses[4];
  for (const std::string& clause : clauses) EXPECT_EQ(clause.find(" dt 2 "), std::string::npos) << clause;
}

TEST_F(PlotScriptTest, ALegendOfTheWrongLengthSaysHowManyLinesThereAre) {
  PlotRequest r;
  r.signals = {"angle.y"};
  r.legend = {"roll", "pitch"};
  try {
    Script(r);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the figure has 3 (angle.y[0], angle.y[1], angle.y[2]), got 2"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(PlotScriptTest, AReferenceIsDashedInTheFirstPanel) {
  PlotRequest r;
  r.panels = {{{"angle.y[0]"}, "angle", {"ref.y"}}, {{"held.y"}, "held", {}}};
  const std::string script = Script(r);
  const std::vector<std::string> plots = LinesStarting(script, "plot ");
  ASSERT_EQ(plots.size(), 2u);
  const std::vector<std::string> first = Clauses(script);
  ASSERT_EQ(first.size(), 2u);
  // One reference column: black, dashed, drawn as steps (it is a step).
  EXPECT_NE(first[1].find(R"x(using 1:3 with steps lw 1.5 dt 2 lc rgb "black" title "ref.y[0] (reference)")x"),
            std::string::npos)
      << first[1];
  EXPECT_EQ(plots[1].find("reference"), std::string::npos) << plots[1];
  // Dashed is the reference's alone: the line it stands beside is solid.
  EXPECT_NE(first[0].find(" dt 1 "), std::string::npos) << first[0];
}

TEST_F(PlotScriptTest, LogAxesLabelPowersOfTenOverDecadesAndNumbersOverLess) {
  PlotRequest r;
  r.signals = {"angle.y[2]"};  // from 0.001 to 4: three decades
  r.logy = true;
  r.logx = true;  // from 0.1 s to 4 s: less than two decades
  const std::string script = Script(r);
  EXPECT_NE(script.find("set logscale y 10\nset format y \"10^{%L}\"\n"), std::string::npos) << script;
  EXPECT_NE(script.find("set logscale x 10\nset format x \"%h\"\n"), std::string::npos) << script;
  EXPECT_NE(script.find(" enhanced"), std::string::npos) << "10^{n} needs enhanced text";
  r.signals = {"held.y"};
  r.from = 0.0;
  r.to = 0.5;  // held.y is 0 there: nothing to draw on a log axis
  EXPECT_THROW(Script(r), InputError);
}

TEST_F(PlotScriptTest, EveryTextIsAQuotedStringDrawnAsWritten) {
  const fs::path csv = dir_ / "hostile.csv";
  std::ofstream(csv) << "t,`touch x`[0],a_b{c}\n0,1,2\n1,2,3\n";
  PlotRequest r;
  r.csv = {csv.string()};
  r.signals = {"`touch x`", "a_b{c}"};
  r.title = "it's \"q\" $(y)\nsystem(\"z\")";
  r.ylabel = "@macro";
  const std::string script = Script(r);
  EXPECT_NE(script.find(R"x(set title "it's \"q\" $(y) system(\"z\")" noenhanced)x"), std::string::npos) << script;
  EXPECT_NE(script.find(R"x(set ylabel "@macro" noenhanced)x"), std::string::npos) << script;
  EXPECT_NE(script.find(R"x(title "\140touch x\140[0]" noenhanced)x"), std::string::npos) << script;
  EXPECT_NE(script.find(R"x(title "a_b{c}" noenhanced)x"), std::string::npos) << script;
  EXPECT_EQ(script.find('`'), std::string::npos);
  EXPECT_TRUE(LinesStarting(script, "system").empty());
}

TEST_F(PlotTest, EveryOptionTogetherDrawsAPng) {
  PlotRequest r;
  r.csv = {csv_, csv_};
  r.labels = {"one", "two"};
  r.panels = {{{"a"}, "a", {"b"}}, {{"b"}, "b", {}}};
  r.legend = {"first", "second", "third"};
  r.steps = {"a[0]"};
  r.logx = r.logy = true;
  r.title = "every option";
  r.out = (dir_ / "all.png").string();
  Plot(r);
  const std::string png = ReadAll(r.out);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace blockflow
