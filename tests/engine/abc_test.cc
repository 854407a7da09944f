// The artificial bee colony on functions whose minimum is known.
#include "blockflow/engine/study/abc.h"

#include <gtest/gtest.h>

#include <cmath>

namespace blockflow {
namespace {

BatchCost Pointwise(std::function<double(const std::vector<double>&)> f) {
  return [f](const std::vector<std::vector<double>>& points) {
    std::vector<double> c;
    for (const auto& p : points) c.push_back(f(p));
    return c;
  };
}

double Sphere(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return s;
}

double Rosenbrock(const std::vector<double>& x) {
  return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
}

TEST(AbcTest, ReachesBelowOneInAMillionOnAFiveDimensionalSphere) {
  AbcOptions o;
  o.colony_size = 40;
  o.max_cycles = 500;
  o.seed = 3;
  AbcResult r = MinimizeAbc(std::vector<double>(5, -5), std::vector<double>(5, 5), Pointwise(Sphere), o);
  EXPECT_LT(r.best_cost, 1e-6);
  EXPECT_EQ(r.best_cost, Sphere(r.best));
  std::cout << "sphere: " << r.best_cost << " after " << r.evaluations << " evaluations\n";
}

TEST(AbcTest, LandsNearTheRosenbrockMinimumWithinItsBudget) {
  // Single-coordinate moves crawl along the curved valley: the standard
  // colony (20 bees, limit SN * D) needs about 10^6 evaluations in 2-D.
  AbcOptions o;
  o.max_cycles = 1000000;
  o.max_evaluations = 1000000;  // the stated budget
  o.seed = 1;
  AbcResult r = MinimizeAbc({-2, -2}, {2, 2}, Pointwise(Rosenbrock), o);
  EXPECT_LE(r.evaluations, 1000000 + 21);
  EXPECT_NEAR(r.best[0], 1.0, 1e-2);
  EXPECT_NEAR(r.best[1], 1.0, 1e-2);
  std::cout << "rosenbrock: (" << r.best[0] << ", " << r.best[1] << ") cost " << r.best_cost
            << " after " << r.evaluations << " evaluations\n";
}

TEST(AbcTest, EveryCandidateStaysWithinTheBounds) {
  const std::vector<double> lo = {1, -3, 0.5}, hi = {2, -1, 0.6};
  bool inside = true;
  AbcOptions o;
  o.max_cycles = 50;
  // The minimum of the sphere is outside the box: bees push on the walls.
  MinimizeAbc(lo, hi,
              [&](const std::vector<std::vector<double>>& points) {
                std::vector<double> c;
                for (const auto& p : points) {
                  for (size_t j = 0; j < p.size(); ++j) inside = inside && p[j] >= lo[j] && p[j] <= hi[j];
                  c.push_back(Sphere(p));
                }
                return c;
              },
              o);
  EXPECT_TRUE(inside);
}

TEST(AbcTest, TheSameSeedGivesTheSameHistoryBitForBit) {
  AbcOptions o;
  o.max_cycles = 40;
  o.seed = 9;
  AbcResult a = MinimizeAbc({-2, -2}, {2, 2}, Pointwise(Rosenbrock), o);
  AbcResult b = MinimizeAbc({-2, -2}, {2, 2}, Pointwise(Rosenbrock), o);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].best, b.history[i].best);
    EXPECT_EQ(a.history[i].mean, b.history[i].mean);
    EXPECT_EQ(a.history[i].evaluations, b.history[i].evaluations);
  }
  o.seed = 10;
  AbcResult c = MinimizeAbc({-2, -2}, {2, 2}, Pointwise(Rosenbrock), o);
  EXPECT_NE(a.history[1].mean, c.history[1].mean);
}

TEST(AbcTest, AFailingCandidateCostsInfinityAndTheSearchGoesOn) {
  // Half the box "makes the solver fail": the cost is NaN there.
  AbcOptions o;
  o.max_cycles = 200;
  long failures = 0;
  AbcResult r = MinimizeAbc({-1, -1}, {1, 1},
                            [&](const std::vector<std::vector<double>>& points) {
                              std::vector<double> c;
                              for (const auto& p : points) {
                                if (p[0] < 0) {
                                  ++failures;
                                  c.push_back(NAN);
                                } else {
                                  c.push_back(Sphere({p[0] - 0.5, p[1]}));
                                }
                              }
                              return c;
                            },
                            o);
  EXPECT_GT(failures, 0);
  // With seed 1 every point of the initial colony lands where runs fail.
  EXPECT_TRUE(std::isinf(r.history[0].best));
  EXPECT_TRUE(std::isinf(r.history[0].mean));
  EXPECT_TRUE(std::isfinite(r.best_cost));
  EXPECT_NEAR(r.best[0], 0.5, 1e-3);
  EXPECT_NEAR(r.best[1], 0.0, 1e-3);
  EXPECT_TRUE(std::isfinite(r.history.back().mean));
}

TEST(AbcTest, HistoryIsMonotoneAndCountsEvaluations) {
  AbcOptions o;
  o.colony_size = 10;
  o.max_cycles = 30;
  AbcResult r = MinimizeAbc({-5, -5, -5}, {5, 5, 5}, Pointwise(Sphere), o);
  ASSERT_EQ(r.history.size(), 31u);
  EXPECT_EQ(r.history[0].evaluations, 5);
  for (size_t i = 1; i < r.history.size(); ++i) {
    EXPECT_LE(r.history[i].best, r.history[i - 1].best);
    // 5 employed + 5 onlooker evaluations, and at most one scout.
    const long step = r.history[i].evaluations - r.history[i - 1].evaluations;
    EXPECT_TRUE(step == 10 || step == 11) << step;
  }
  EXPECT_EQ(r.evaluations, r.history.back().evaluations);
}

TEST(AbcTest, BadSettingsAreRefused) {
  AbcOptions o;
  o.colony_size = 3;
  EXPECT_THROW(MinimizeAbc({0}, {1}, Pointwise(Sphere), o), std::invalid_argument);
  EXPECT_THROW(MinimizeAbc({1}, {0}, Pointwise(Sphere), AbcOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace blockflow
