#include "blockflow/blocks/math/selector.h"

#include <gtest/gtest.h>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;

TEST(SelectorTest, SelectorPicksByZeroBasedIndexInAnyOrderWithRepeats) {
  BlockHarness h(std::make_unique<Selector>("s", std::vector<int>{3, 0, 0, 2}, 4));
  EXPECT_EQ(h.block().input(0).width, 4);
  EXPECT_EQ(h.block().output(0).width, 4);
  h.SetInput("u", {10.0, 20.0, 30.0, 40.0});
  EXPECT_EQ(h.Output("y"), (std::vector<double>{40.0, 10.0, 10.0, 30.0}));
  EXPECT_EQ(h.block().output(0).feedthrough, std::vector<int>{0});
}

TEST(SelectorTest, SelectorTakesItsInputWidthFromTheDriver) {
  auto log = Simulate(R"(
file_format: 1
t_end: 0.1
blocks:
  a: {type: constant, value: [10, 20, 30, 40, 50]}
  s: {type: selector, indices: [4, 1]}
log: [s.y]
connections:
  - a.y -> s.u
)");
  EXPECT_EQ(log->value(0, 0), 50.0);
  EXPECT_EQ(log->value(0, 1), 20.0);
}

TEST(SelectorTest, SelectorRejectsAnIndexAtOrBeyondTheInputWidth) {
  EXPECT_THROW(Selector("s", {3}, 3), std::invalid_argument);
  InputError e = LoadError(R"(
file_format: 1
blocks:
  a: {type: constant, value: [1, 2, 3]}
  s: {type: selector,
      indices: [0, 3]}
connections:
  - a.y -> s.u
)");
  const Diagnostic* d = FindDiagnostic(e, ErrorKind::kOutOfRange);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->loc.line, 6);  // cites the indices
  EXPECT_NE(d->message.find("3"), std::string::npos) << d->message;
}

TEST(SelectorTest, SelectorWidthIsTheInputWidth) {
  // width: 4 declares the input, so a width-3 driver is a mismatch.
  InputError e = LoadError(R"(
file_format: 1
blocks:
  a: {type: constant, value: [1, 2, 3]}
  s: {type: selector, width: 4, indices: [3]}
connections:
  - a.y -> s.u
)");
  FindDiagnostic(e, ErrorKind::kWidthMismatch);
}

TEST(SelectorTest, SelectorRejectsNegativeAndFractionalIndices) {
  const char* kDiagram = R"(
file_format: 1
blocks:
  a: {type: constant, value: [1, 2, 3]}
  s: {type: selector, indices: %s}
connections:
  - a.y -> s.u
)";
  char text[256];
  std::snprintf(text, sizeof text, kDiagram, "[-1]");
  FindDiagnostic(LoadError(text), ErrorKind::kOutOfRange);
  std::snprintf(text, sizeof text, kDiagram, "[0.5]");
  FindDiagnostic(LoadError(text), ErrorKind::kBadValue);
}

}  // namespace
}  // namespace blockflow
