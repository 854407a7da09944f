#include "blockflow/blocks/nonlinear/saturation.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"
#include "blockflow/engine/context.h"

namespace blockflow {
namespace {

using testing::FindDiagnostic;
using testing::Load;
using testing::LoadError;

TEST(SaturationTest, SaturationPassesValuesInsideAndClampsValuesOutside) {
  BlockHarness h(std::make_unique<Saturation>("sat", std::vector<double>{-1.0, 0.0},
                                              std::vector<double>{2.0, 0.5}, 2));
  const std::vector<std::pair<double, double>> cases = {
      {-5.0, 0.25}, {-1.0, 0.0}, {0.3, -0.1}, {2.0, 0.5}, {7.0, 9.0}};
  for (auto [a, b] : cases) {
    h.SetInput("u", {a, b});
    EXPECT_EQ(h.Output("y"),
              (std::vector<double>{a < -1.0 ? -1.0 : a > 2.0 ? 2.0 : a,
                                   b < 0.0 ? 0.0 : b > 0.5 ? 0.5 : b}));
  }
}

TEST(SaturationTest, SaturationIsIdempotent) {
  BlockHarness h(std::make_unique<Saturation>("sat", std::vector<double>{-0.3},
                                              std::vector<double>{0.8}, 1));
  for (double u : {-4.0, -0.3, 0.1, 0.8, 3.0}) {
    h.SetInput("u", {u});
    const double once = h.Output("y")[0];
    h.SetInput("u", {once});
    EXPECT_EQ(h.Output("y")[0], once);
  }
}

TEST(SaturationTest, SaturationDefaultsToPlusMinusOneAndTheDriversWidth) {
  LoadedDiagram d = Load(R"(
file_format: 1
blocks:
  a:   {type: constant, value: [3, -3, 0.5]}
  sat: {type: saturation}
connections:
  - a.y -> sat.u
)");
  const Block& b = d.diagram->block(d.diagram->FindBlock("sat"));
  EXPECT_EQ(b.input(0).width, 3);
  EXPECT_EQ(b.parameter(b.FindParameter("lower")).value, (std::vector<double>{-1, -1, -1}));
  EXPECT_EQ(b.parameter(b.FindParameter("upper")).value, (std::vector<double>{1, 1, 1}));
}

TEST(SaturationTest, SaturationRejectsLowerAboveUpper) {
  EXPECT_THROW(Saturation("sat", {1.0}, {0.0}, 1), std::invalid_argument);
  InputError e = LoadError(R"(
file_format: 1
blocks:
  a:   {type: constant, value: [1, 2]}
  sat: {type: saturation, lower: [0, 3], upper: 2}
connections:
  - a.y -> sat.u
)");
  FindDiagnostic(e, ErrorKind::kOutOfRange);
}

TEST(SaturationTest, SaturationLimitsCanBeOverriddenFromTheContext) {
  BlockHarness h(std::make_unique<Saturation>("sat", std::vector<double>{-1.0},
                                              std::vector<double>{1.0}, 1));
  const std::vector<double> upper{0.25};
  h.context().SetParameter(h.context().diagram().FindBlock("sat"),
                           h.block().FindParameter("upper"), upper);
  h.SetInput("u", {0.9});
  EXPECT_EQ(h.Output("y")[0], 0.25);
}

}  // namespace
}  // namespace blockflow
