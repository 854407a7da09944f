#include "blockflow/engine/tools/plot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "blockflow/engine/diagnostics.h"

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
  r.panels = {{{"a"}, "first panel"}, {{"b"}, "second panel"}};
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
  r.panels = {{{"a"}, ""}, {{"bb"}, ""}};
  r.out = (dir_ / "fig.svg").string();
  try {
    Plot(r);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'b'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace blockflow
