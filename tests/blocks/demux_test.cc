#include "blockflow/blocks/math/demux.h"

#include <gtest/gtest.h>

#include "block_test_util.h"
#include "blockflow/blocks/math/mux.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::FindDiagnostic;
using testing::LoadError;

TEST(DemuxTest, DemuxSplitsItsInputIntoConsecutivePieces) {
  BlockHarness h(std::make_unique<Demux>("d", std::vector<int>{2, 1, 3}));
  EXPECT_EQ(h.block().input(0).width, 6);
  ASSERT_EQ(h.block().num_outputs(), 3);
  h.SetInput("u", {1, 2, 3, 4, 5, 6});
  EXPECT_EQ(h.Output("y0"), (std::vector<double>{1, 2}));
  EXPECT_EQ(h.Output("y1"), (std::vector<double>{3}));
  EXPECT_EQ(h.Output("y2"), (std::vector<double>{4, 5, 6}));
}

TEST(DemuxTest, DemuxOfAMuxGivesBackTheMuxInputs) {
  // Harness round trip: mux [3, 1] -> demux [3, 1].
  BlockHarness mux(std::make_unique<Mux>("m", std::vector<int>{3, 1}));
  mux.SetInput("u0", {-1.0, 0.5, 9.0});
  mux.SetInput("u1", {7.0});
  BlockHarness demux(std::make_unique<Demux>("d", std::vector<int>{3, 1}));
  demux.SetInput("u", mux.Output("y"));
  EXPECT_EQ(demux.Output("y0"), (std::vector<double>{-1.0, 0.5, 9.0}));
  EXPECT_EQ(demux.Output("y1"), (std::vector<double>{7.0}));
}

TEST(DemuxTest, EveryDemuxOutputFeedsThroughFromItsInput) {
  Demux d("d", {1, 1, 1});
  for (int i = 0; i < d.num_outputs(); ++i) EXPECT_EQ(d.output(i).feedthrough, std::vector<int>{0});
  EXPECT_TRUE(d.sample_time().is_inherited());
}

TEST(DemuxTest, DemuxDrivenByASignalOfTheWrongWidthIsAWidthMismatch) {
  InputError e = LoadError(R"(
file_format: 1
blocks:
  a: {type: constant, value: [1, 2, 3]}
  d: {type: demux, widths: [1, 1]}
connections:
  - a.y -> d.u
)");
  FindDiagnostic(e, ErrorKind::kWidthMismatch);
}

}  // namespace
}  // namespace blockflow
