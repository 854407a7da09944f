#include "blockflow/blocks/sources/piecewise.h"

#include <gtest/gtest.h>

#include <numbers>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/block_harness.h"
#include "blockflow/engine/load/loader.h"

namespace blockflow {
namespace {

TEST(PiecewiseTest, EachLevelIsHeldUntilTheNextTime) {
  BlockHarness h(std::make_unique<Piecewise>("p", std::vector<double>{1.0, 2.0, 4.0},
                                             std::vector<double>{10, 20, 30}, 1));
  auto at = [&](double t) {
    h.SetTime(t);
    return h.Output("y")[0];
  };
  EXPECT_EQ(at(0.0), 10);  // before the first time: the first level
  EXPECT_EQ(at(1.0), 10);
  EXPECT_EQ(at(1.999), 10);
  EXPECT_EQ(at(2.0), 20);
  EXPECT_EQ(at(2.0 - 1e-13), 20);  // within 1e-12: reached
  EXPECT_EQ(at(3.5), 20);
  EXPECT_EQ(at(4.0), 30);
  EXPECT_EQ(at(1e6), 30);
  h.SetTime(3.0);
  EXPECT_EQ(h.Output("ydot")[0], 0.0);
  EXPECT_EQ(h.Output("yddot")[0], 0.0);
}

TEST(PiecewiseTest, RowsMayGiveOneValuePerChannelWithUnits) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagramFromString(
      "file_format: 1\nblocks:\n  p: {type: piecewise, points: [[0, 0, 1, 2], [\"2 s\", \"90 deg\", "
      "3, 4]]}\n",
      "p.yaml", registry);
  const Block& b = d.diagram->block(d.diagram->FindBlock("p"));
  EXPECT_EQ(b.output(0).width, 3);
  const std::vector<double>& points = b.parameter(b.FindParameter("points")).value;
  ASSERT_EQ(points.size(), 8u);
  EXPECT_EQ(points[4], 2.0);
  EXPECT_DOUBLE_EQ(points[5], std::numbers::pi / 2);
}

TEST(PiecewiseTest, OneValuePerRowIsUsedForEveryChannel) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagramFromString(
      "file_format: 1\nblocks:\n  p: {type: piecewise, width: 3, points: [[0, 5], [1, 6]]}\n",
      "p.yaml", registry);
  const Block& b = d.diagram->block(d.diagram->FindBlock("p"));
  EXPECT_EQ(b.parameter(0).value, (std::vector<double>{0, 5, 5, 5, 1, 6, 6, 6}));
}

TEST(PiecewiseTest, TimesThatDoNotIncreaseAreRefused) {
  BlockRegistry registry = BuiltinBlockRegistry();
  try {
    LoadDiagramFromString("file_format: 1\nblocks:\n  p: {type: piecewise, points: [[1, 0], [1, 2]]}\n",
                          "p.yaml", registry);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.Has(ErrorKind::kBadValue)) << e.what();
    EXPECT_EQ(e.diagnostics()[0].loc.line, 3);
  }
}

}  // namespace
}  // namespace blockflow
