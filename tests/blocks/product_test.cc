#include "blockflow/blocks/math/product.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::Load;
using testing::LoadError;
using testing::Simulate;

TEST(ProductTest, ProductMultipliesElementwise) {
  BlockHarness h(std::make_unique<Product>("p", "***", 2));
  h.SetInput("u0", {2.0, -1.0});
  h.SetInput("u1", {3.0, 4.0});
  h.SetInput("u2", {0.5, -2.0});
  EXPECT_EQ(h.Output("y"), (std::vector<double>{3.0, 8.0}));
}

TEST(ProductTest, ProductDividesByTheInputsMarkedWithSlash) {
  BlockHarness quotient(std::make_unique<Product>("p", "*/", 2));
  quotient.SetInput("u0", {3.0, -8.0});
  quotient.SetInput("u1", {4.0, 2.0});
  EXPECT_EQ(quotient.Output("y"), (std::vector<double>{0.75, -4.0}));

  BlockHarness reciprocal(std::make_unique<Product>("p", "/", 1));
  reciprocal.SetInput("u0", {8.0});
  EXPECT_EQ(reciprocal.Output("y")[0], 0.125);

  // (u0 / u1) * u2 equals u0 * u2 / u1.
  BlockHarness mixed(std::make_unique<Product>("p", "*/*", 1));
  mixed.SetInput("u0", {6.0});
  mixed.SetInput("u1", {4.0});
  mixed.SetInput("u2", {10.0});
  EXPECT_DOUBLE_EQ(mixed.Output("y")[0], 6.0 * 10.0 / 4.0);
}

TEST(ProductTest, ProductFeedsThroughFromEveryInput) {
  Product p("p", "*/*", 3);
  EXPECT_EQ(p.num_inputs(), 3);
  EXPECT_EQ(p.output(0).feedthrough, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(p.output(0).width, 3);
}

TEST(ProductTest, ProductDefaultMultipliesTwoInputsOfTheDriversWidth) {
  LoadedDiagram d = Load(R"(
file_format: 1
blocks:
  a: {type: constant, value: [1, 2, 3]}
  b: {type: constant, value: [4, 5, 6]}
  p: {type: product}
connections:
  - a.y -> p.u0
  - b.y -> p.u1
)");
  const Block& p = d.diagram->block(d.diagram->FindBlock("p"));
  EXPECT_EQ(p.num_inputs(), 2);
  EXPECT_EQ(p.output(0).width, 3);
}

TEST(ProductTest, ProductRejectsOperationsOtherThanTimesAndDivide) {
  EXPECT_THROW(Product("p", "*+", 1), std::invalid_argument);
  EXPECT_THROW(Product("p", "", 1), std::invalid_argument);
  InputError e = LoadError(R"(
file_format: 1
blocks:
  a: {type: constant, value: 1}
  p: {type: product, ops: "*x"}
connections:
  - a.y -> p.u0
  - a.y -> p.u1
)");
  FindDiagnostic(e, ErrorKind::kBadValue);
}

TEST(ProductTest, SineTimesItselfIsHalfOfOneMinusCosineAtDoubleFrequency) {
  // sin^2(w t) = 1/2 + 1/2 sin(2 w t - pi/2).
  auto log = Simulate(R"(
file_format: 1
t_end: 1
log_dt: 0.01
blocks:
  s:   {type: sine, frequency: 1.3}
  sq:  {type: product, ops: "**"}
  ref: {type: sine, amplitude: 0.5, frequency: 2.6, phase: "= -pi / 2", bias: 0.5}
connections:
  - s.y -> sq.u0
  - s.y -> sq.u1
log: [sq.y, ref.y]
)");
  const std::vector<double> sq = Column(*log, "sq.y[0]");
  const std::vector<double> ref = Column(*log, "ref.y[0]");
  for (size_t k = 0; k < sq.size(); ++k) EXPECT_NEAR(sq[k], ref[k], 1e-12);
}

TEST(ProductTest, DivisionByZeroStopsTheRunNamingTheBlock) {
  LoadedDiagram d = Load(R"(
file_format: 1
t_end: 1
blocks:
  a: {type: constant, value: 1}
  z: {type: constant, value: 0}
  q: {type: product, ops: "*/"}
connections:
  - a.y -> q.u0
  - z.y -> q.u1
)");
  Simulator sim(*d.diagram, d.options);
  try {
    sim.Run();
    ADD_FAILURE() << "the run did not stop";
  } catch (const SimulationError& e) {
    EXPECT_EQ(e.block(), "q");
  }
}

}  // namespace
}  // namespace blockflow
