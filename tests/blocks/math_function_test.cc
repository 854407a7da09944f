#include "blockflow/blocks/math/math_function.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"
#include "blockflow/solvers/ode_system.h"

namespace blockflow {
namespace {

using testing::Load;
using V = std::vector<double>;
using F = MathFunction::Function;
constexpr double kPi = std::numbers::pi;

V One(F f, const V& u) {
  BlockHarness h(std::make_unique<MathFunction>("m", f, static_cast<int>(u.size())));
  h.SetInput("u", u);
  return h.Output("y");
}

V Two(F f, const V& u, const V& v) {
  BlockHarness h(std::make_unique<MathFunction>("m", f, static_cast<int>(u.size())));
  h.SetInput("u", u);
  h.SetInput("v", v);
  return h.Output("y");
}

TEST(MathFunctionTest, ExpAndLogAreInverses) {
  const V x{0.25, 1.0, 3.0, 1e-3};
  const V logs = One(F::kLog, x);
  const V back = One(F::kExp, logs);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(back[i], x[i], 1e-14 * x[i]);
  EXPECT_DOUBLE_EQ(One(F::kLog, {std::numbers::e})[0], 1.0);
  EXPECT_DOUBLE_EQ(One(F::kExp, {0.0})[0], 1.0);
  EXPECT_EQ(One(F::kLog10, {1000.0, 0.01}), (V{3.0, -2.0}));
}

TEST(MathFunctionTest, PowersRootsSquareAndReciprocal) {
  EXPECT_EQ(One(F::kSqrt, {9.0, 0.0, 2.25}), (V{3.0, 0.0, 1.5}));
  EXPECT_EQ(One(F::kSquare, {-3.0, 0.5}), (V{9.0, 0.25}));
  EXPECT_EQ(One(F::kReciprocal, {4.0, -0.5}), (V{0.25, -2.0}));
  // u^v: a whole power of a negative base is defined; 0^0 = 1 as in MATLAB.
  EXPECT_EQ(Two(F::kPow, {2.0, -2.0, 9.0, 0.0}, {10.0, 3.0, 0.5, 0.0}),
            (V{1024.0, -8.0, 3.0, 1.0}));
}

TEST(MathFunctionTest, TrigonometricFunctionsAtKnownAngles) {
  const V s = One(F::kSin, {kPi / 6, kPi / 2, -kPi / 2});
  EXPECT_NEAR(s[0], 0.5, 1e-15);
  EXPECT_EQ(s[1], 1.0);
  EXPECT_EQ(s[2], -1.0);
  EXPECT_NEAR(One(F::kCos, {kPi / 3})[0], 0.5, 1e-15);
  EXPECT_NEAR(One(F::kCos, {kPi})[0], -1.0, 1e-15);
  EXPECT_NEAR(One(F::kTan, {kPi / 4})[0], 1.0, 1e-15);
  EXPECT_NEAR(One(F::kAsin, {0.5})[0], kPi / 6, 1e-15);
  EXPECT_NEAR(One(F::kAcos, {0.0})[0], kPi / 2, 1e-15);
  EXPECT_NEAR(One(F::kAcos, {-1.0})[0], kPi, 1e-15);
  EXPECT_NEAR(One(F::kAtan, {1.0})[0], kPi / 4, 1e-15);
}

TEST(MathFunctionTest, Atan2GivesTheAngleInEveryQuadrant) {
  // atan2(u, v): u the ordinate, v the abscissa.
  const V y = Two(F::kAtan2, {1.0, 1.0, -1.0, -1.0, 1.0, 0.0, std::sqrt(3.0)},
                  {1.0, -1.0, -1.0, 1.0, 0.0, -1.0, 1.0});
  const V angle{kPi / 4, 3 * kPi / 4, -3 * kPi / 4, -kPi / 4, kPi / 2, kPi, kPi / 3};
  for (size_t i = 0; i < angle.size(); ++i) EXPECT_NEAR(y[i], angle[i], 1e-15) << i;
}

TEST(MathFunctionTest, HyperbolicFunctionsFromTheirDefinitions) {
  const double e = std::numbers::e;
  EXPECT_NEAR(One(F::kSinh, {1.0})[0], (e - 1 / e) / 2, 1e-15);
  EXPECT_NEAR(One(F::kCosh, {1.0})[0], (e + 1 / e) / 2, 1e-15);
  EXPECT_NEAR(One(F::kTanh, {1.0})[0], (e * e - 1) / (e * e + 1), 1e-15);
  // cosh^2 - sinh^2 = 1.
  const V x{-2.0, 0.3, 1.7};
  const V sh = One(F::kSinh, x);
  const V ch = One(F::kCosh, x);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(ch[i] * ch[i] - sh[i] * sh[i], 1.0, 1e-13);
}

TEST(MathFunctionTest, HypotIsTheLengthOfTheHypotenuse) {
  EXPECT_EQ(Two(F::kHypot, {3.0, -5.0, 0.0}, {4.0, 12.0, -2.0}), (V{5.0, 13.0, 2.0}));
}

TEST(MathFunctionTest, RemTakesTheSignOfTheDividendModOfTheDivisor) {
  // MATLAB: rem(-7, 3) = -1, mod(-7, 3) = 2, rem(7, -3) = 1, mod(7, -3) = -2.
  EXPECT_EQ(Two(F::kRem, {-7.0, 7.0, 7.5, 6.0}, {3.0, -3.0, 2.0, 3.0}), (V{-1.0, 1.0, 1.5, 0.0}));
  EXPECT_EQ(Two(F::kMod, {-7.0, 7.0, 7.5, -6.0}, {3.0, -3.0, 2.0, 3.0}), (V{2.0, -2.0, 1.5, 0.0}));
  EXPECT_EQ(Two(F::kMod, {5.0}, {0.0}), (V{5.0}));  // mod(u, 0) = u
}

TEST(MathFunctionTest, InputsOutsideTheDomainAreErrorsNotNaN) {
  EXPECT_THROW(One(F::kLog, {1.0, -1.0}), RecoverableRhsError);
  EXPECT_THROW(One(F::kLog, {0.0}), RecoverableRhsError);
  EXPECT_THROW(One(F::kLog10, {0.0}), RecoverableRhsError);
  EXPECT_THROW(One(F::kSqrt, {-1e-12}), RecoverableRhsError);
  EXPECT_THROW(One(F::kAsin, {1.5}), RecoverableRhsError);
  EXPECT_THROW(One(F::kAcos, {-1.01}), RecoverableRhsError);
  EXPECT_THROW(One(F::kReciprocal, {0.0}), RecoverableRhsError);
  EXPECT_THROW(Two(F::kPow, {-8.0}, {1.0 / 3.0}), RecoverableRhsError);
  EXPECT_THROW(Two(F::kPow, {0.0}, {-1.0}), RecoverableRhsError);
  EXPECT_THROW(Two(F::kRem, {1.0}, {0.0}), RecoverableRhsError);
  try {
    One(F::kLog, {2.0, -3.0});
  } catch (const RecoverableRhsError& e) {
    EXPECT_NE(std::string(e.what()).find("u[1]"), std::string::npos) << e.what();
  }
}

TEST(MathFunctionTest, OnlyTheTwoArgumentFunctionsHaveTheSecondInput) {
  EXPECT_EQ(MathFunction("m", F::kLog, 2).num_inputs(), 1);
  MathFunction pow("m", F::kPow, 2);
  EXPECT_EQ(pow.num_inputs(), 2);
  EXPECT_EQ(pow.input(1).name, "v");
  EXPECT_EQ(pow.output(0).feedthrough, (std::vector<int>{0, 1}));
  EXPECT_THROW(MathFunction::FunctionNamed("logg"), std::invalid_argument);
  EXPECT_EQ(MathFunction::FunctionNamed("atan2"), F::kAtan2);
}

// x' = -1 from x(0) = 1: log x fails when x reaches 0 at t = 1, whether the
// block is read at major steps only or inside the solver's evaluations
// (feeding an integrator).
TEST(MathFunctionTest, LogOfADecreasingSignalStopsTheRunWhenItReachesZero) {
  for (const char* feeds : {"", "  - m.y -> z.u\n"}) {
    SCOPED_TRACE(feeds);
    LoadedDiagram d = Load(std::string(R"(
file_format: 1
t_end: 3
log_dt: 0.1
blocks:
  slope: {type: constant, value: -1}
  x: {type: integrator, initial: 1}
  m: {type: math, function: log}
  z: {type: integrator}
connections:
  - slope.y -> x.u
  - x.y -> m.u
)") + feeds + (*feeds ? "" : "  - slope.y -> z.u\n"));
    Simulator sim(*d.diagram, d.options);
    try {
      sim.Run();
      ADD_FAILURE() << "the run did not stop";
    } catch (const SimulationError& e) {
      EXPECT_EQ(e.block(), "m");
      EXPECT_GE(e.time(), 1.0 - 1e-6);
      EXPECT_LE(e.time(), 1.1 + 1e-9);
      EXPECT_NE(e.reason().find("log of an input <= 0"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace blockflow
