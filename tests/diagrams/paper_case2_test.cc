// The paper's case 2 (docs/RESULTS.md): the Monte Carlo sweeps of
// diagrams/paper/case2_*.sweep.yaml, 200 runs each with the plant's inertia
// drawn as I (1 + U[0, 0.25]) per axis, give the table's mean, worst and std
// of the RMS tracking error and of the RMS torque. If the numbers drift,
// this fails, not just the page. The figures below are the page's, rounded
// as it prints them; the tolerances cover the rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/study/sweep.h"
#include "blockflow/engine/study/tune.h"

namespace blockflow {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Row {
  double mean, worst, std;
};

struct Expected {
  std::string controller;
  Row error[3];   // deg, roll/pitch/yaw
  Row torque[3];  // N m
};

const Expected kTable[] = {
    {"smc_leso",
     {{0.2252, 0.2549, 0.0121}, {0.5425, 0.6074, 0.0268}, {0.5856, 0.7122, 0.0534}},
     {{0.7874, 0.8038, 0.0059}, {0.7949, 0.8089, 0.0059}, {0.8002, 0.8007, 0.0003}}},
    {"smc_neso",
     {{0.3053, 0.3082, 0.0013}, {0.4005, 0.4041, 0.0017}, {0.2350, 0.2381, 0.0012}},
     {{0.0923, 0.1025, 0.0061}, {0.1284, 0.1441, 0.0086}, {0.0514, 0.0576, 0.0035}}},
    {"ladrc",
     {{7.4601, 7.4645, 0.0022}, {9.1767, 9.1830, 0.0039}, {5.7209, 5.7224, 0.0007}},
     {{0.0663, 0.0739, 0.0043}, {0.0963, 0.1084, 0.0065}, {0.0291, 0.0335, 0.0021}}},
};

// ctest lists a parameter by its controller, not by its bytes.
void PrintTo(const Expected& e, std::ostream* os) { *os << e.controller; }

Row Aggregate(const SweepOutcome& o, size_t metric, double unit) {
  std::vector<double> v;
  for (const SweepRun& r : o.runs) {
    EXPECT_TRUE(r.outcome.ok) << "run " << r.index << ": " << r.outcome.failure;
    v.push_back(r.outcome.values[metric] / unit);
  }
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  double var = 0.0;
  for (double x : v) var += (x - mean) * (x - mean);
  return {mean, *std::max_element(v.begin(), v.end()), std::sqrt(var / v.size())};
}

void ExpectRow(const Row& got, const Row& want, const std::string& what) {
  // The page prints 4 decimals: half a unit of the last, and 1e-4 more.
  constexpr double kPrinted = 1.5e-4;
  EXPECT_NEAR(got.mean, want.mean, kPrinted) << what << " mean";
  EXPECT_NEAR(got.worst, want.worst, kPrinted) << what << " worst";
  EXPECT_NEAR(got.std, want.std, kPrinted) << what << " std";
}

class PaperCase2 : public ::testing::TestWithParam<Expected> {};

TEST_P(PaperCase2, MonteCarloTableRows) {
  const Expected& e = GetParam();
  const BlockRegistry registry = BuiltinBlockRegistry();
  SweepSpec spec = LoadSweepSpec(std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/paper/case2_" + e.controller +
                                 ".sweep.yaml");
  ASSERT_EQ(spec.runs, 200u);
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const SweepOutcome o = RunSweep(spec, registry, threads, 0, SIZE_MAX, false);
  ASSERT_EQ(o.runs.size(), 200u);
  // Every draw lies in [1, 1.25] on every axis.
  for (const SweepRun& r : o.runs)
    for (double s : r.values) {
      EXPECT_GE(s, 1.0);
      EXPECT_LE(s, 1.25);
    }
  const char* axes[3] = {"roll", "pitch", "yaw"};
  for (int a = 0; a < 3; ++a) {
    ExpectRow(Aggregate(o, a, kDeg), e.error[a], e.controller + " " + axes[a] + " RMS error");
    ExpectRow(Aggregate(o, 3 + a, 1.0), e.torque[a], e.controller + " " + axes[a] + " RMS torque");
  }
}

INSTANTIATE_TEST_SUITE_P(Controllers, PaperCase2, ::testing::ValuesIn(kTable),
                         [](const auto& info) { return info.param.controller; });

}  // namespace
}  // namespace blockflow
