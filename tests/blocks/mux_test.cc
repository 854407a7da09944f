#include "blockflow/blocks/math/mux.h"

#include <gtest/gtest.h>

#include "block_test_util.h"
#include "blockflow/blocks/math/demux.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;

TEST(MuxTest, MuxConcatenatesItsInputsInOrder) {
  BlockHarness h(std::make_unique<Mux>("m", std::vector<int>{1, 3, 2}));
  ASSERT_EQ(h.block().num_inputs(), 3);
  EXPECT_EQ(h.block().input(1).width, 3);
  EXPECT_EQ(h.block().output(0).width, 6);
  h.SetInput("u0", {1.0});
  h.SetInput("u1", {2.0, 3.0, 4.0});
  h.SetInput("u2", {5.0, 6.0});
  EXPECT_EQ(h.Output("y"), (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

TEST(MuxTest, MuxFeedsThroughFromEveryInputAndInheritsItsRate) {
  Mux m("m", {2, 2});
  EXPECT_EQ(m.output(0).feedthrough, (std::vector<int>{0, 1}));
  EXPECT_TRUE(m.sample_time().is_inherited());
}

TEST(MuxTest, MuxRejectsWidthsThatAreNotPositiveIntegers) {
  EXPECT_THROW(Mux("m", {2, 0}), std::invalid_argument);
  const char* kDiagram = R"(
file_format: 1
blocks:
  a: {type: constant, value: 1}
  m: {type: mux, widths: %s}
connections:
  - a.y -> m.u0
)";
  char text[256];
  std::snprintf(text, sizeof text, kDiagram, "[1.5]");
  FindDiagnostic(LoadError(text), ErrorKind::kBadValue);
  std::snprintf(text, sizeof text, kDiagram, "[1, 0]");
  FindDiagnostic(LoadError(text), ErrorKind::kOutOfRange);
}

TEST(MuxTest, MuxThenDemuxIsTheIdentityForAnyPartition) {
  // [1, 3, 2] in, [2, 2, 2] out: the concatenated outputs are the inputs.
  auto log = Simulate(R"(
file_format: 1
t_end: 0.1
blocks:
  a: {type: constant, value: 1}
  b: {type: constant, value: [2, 3, 4]}
  c: {type: ramp, slope: [10, -10]}
  m: {type: mux, widths: [1, 3, 2]}
  d: {type: demux, widths: [2, 2, 2]}
  same: {type: demux, widths: [1, 3, 2]}
connections:
  - a.y -> m.u0
  - b.y -> m.u1
  - c.y -> m.u2
  - m.y -> d.u
  - m.y -> same.u
log: [a.y, b.y, c.y, d.y0, d.y1, d.y2, same.y0, same.y1, same.y2]
)");
  const std::vector<std::string> in = {"a.y[0]", "b.y[0]", "b.y[1]", "b.y[2]", "c.y[0]", "c.y[1]"};
  const std::vector<std::string> out = {"d.y0[0]", "d.y0[1]", "d.y1[0]",
                                        "d.y1[1]", "d.y2[0]", "d.y2[1]"};
  const std::vector<std::string> same = {"same.y0[0]", "same.y1[0]", "same.y1[1]",
                                         "same.y1[2]", "same.y2[0]", "same.y2[1]"};
  ASSERT_GT(log->num_rows(), 2u);
  for (size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(Column(*log, out[i]), Column(*log, in[i])) << in[i];
    EXPECT_EQ(Column(*log, same[i]), Column(*log, in[i])) << in[i];
  }
  EXPECT_NE(Column(*log, "c.y[0]").back(), 0.0);  // the ramp moved: not trivially zero
}

}  // namespace
}  // namespace blockflow
