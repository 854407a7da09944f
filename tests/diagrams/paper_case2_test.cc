// The paper's case 2 (docs/RESULTS.md): the Monte Carlo sweeps of
// diagrams/paper/case2_*.sweep.yaml, 200 runs each with the plant's inertia
// drawn as I (1 + U[0, 0.25]) per axis, give the table's mean, worst and std
// of the RMS tracking error and of the RMS torque. If the numbers drift,
// this fails, not just the page. The figures (paper_case2_table.inc) are the
// page's, rounded as it prints them, written by `make paper-tests`; the
// tolerances cover the rounding. Each controller runs with the overlays the
// page runs it with (the sat law, LADRC's feedforward).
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
  std::string controller;             // the page's id
  std::string diagram;                // diagrams/paper/case2_<diagram>.sweep.yaml
  std::vector<std::string> overlays;  // diagrams/paper/..., before the tuned gains
  std::string tuned;                  // diagrams/tuned/<tuned>.params.yaml
  Row error[3];                       // deg, roll/pitch/yaw
  Row torque[3];                      // N m
};

const Expected kTable[] = {
#include "paper_case2_table.inc"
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
  const std::string root = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/";
  SweepSpec spec = LoadSweepSpec(root + "paper/case2_" + e.diagram + ".sweep.yaml");
  spec.base.load.overlay_files.clear();
  for (const std::string& o : e.overlays) spec.base.load.overlay_files.push_back(root + "paper/" + o);
  spec.base.load.overlay_files.push_back(root + "tuned/" + e.tuned + ".params.yaml");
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
