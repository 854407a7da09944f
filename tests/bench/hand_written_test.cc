// The hand-written Figure 3 loop (bench/hand_written_fig3.h), which knows
// nothing of the engine, against the engine's run of
// diagrams/fig3_smc_leso.yaml: the same trajectory at every 50 Hz hit, with
// CVODE and with ode4, and the same solver work. This is what makes the
// benchmarks' engine/hand-written ratios a comparison of like with like.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "blockflow/bench/hand_written_fig3.h"
#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

using bench::HandWrittenFig3Options;
using bench::HandWrittenFig3Result;
using bench::kFig3LogWidth;

const std::string kFig3 = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/fig3_smc_leso.yaml";

struct EngineRun {
  MemorySink sink{1000};
  SolverStats stats;
  long major_steps = 0;
};

// Runs the shipped diagram; with `ode4_h` > 0 its solver is replaced by
// ode4 with that step.
void RunEngine(double ode4_h, EngineRun* run) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagram(kFig3, registry);
  if (ode4_h > 0.0) {
    d.options.solver.type = SolverConfig::Type::kOde4;
    d.options.solver.h = ode4_h;
  }
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &run->sink);
  sim.Run();
  run->stats = sim.solver_stats();
  run->major_steps = sim.num_major_steps();
}

struct Signal {
  const char* name;
  int first, width;
};
constexpr Signal kSignals[] = {
    {"plant.angles", 0, 3}, {"ctrl.u", 3, 3}, {"observer.z", 6, 9}, {"wind.d", 15, 3}};

// The largest |engine - hand| of every logged column, per signal, printed
// and recorded as test properties; returns the largest over the angles.
double CompareLogs(const EngineRun& engine, const HandWrittenFig3Result& hand,
                   const std::string& label) {
  const MemorySink& s = engine.sink;
  EXPECT_EQ(s.columns().size(), static_cast<size_t>(kFig3LogWidth));
  EXPECT_EQ(s.num_rows(), hand.times.size());
  const size_t rows = std::min(s.num_rows(), hand.times.size());
  double max_time = 0.0;
  double column_max[kFig3LogWidth] = {};
  for (size_t r = 0; r < rows; ++r) {
    max_time = std::max(max_time, std::fabs(s.times()[r] - hand.times[r]));
    for (int c = 0; c < kFig3LogWidth; ++c)
      column_max[c] = std::max(
          column_max[c], std::fabs(s.value(r, c) - hand.values[r * kFig3LogWidth + c]));
  }
  EXPECT_EQ(max_time, 0.0) << "the hits are not at the same times";
  std::printf("[%s] %zu rows; max |engine - hand| per signal (per column):\n", label.c_str(),
              rows);
  double angles = 0.0;
  for (const Signal& sig : kSignals) {
    double m = 0.0;
    std::string columns;
    for (int c = sig.first; c < sig.first + sig.width; ++c) {
      m = std::max(m, column_max[c]);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.3g", columns.empty() ? "" : " ", column_max[c]);
      columns += buf;
    }
    std::printf("  %-13s %.3g  (%s)\n", sig.name, m, columns.c_str());
    ::testing::Test::RecordProperty(label + "." + sig.name, std::to_string(m));
    if (sig.first == 0) angles = m;
  }
  return angles;
}

TEST(HandWrittenFig3, CvodeAgreesWithTheEngineAtEveryHit) {
  EngineRun engine;
  RunEngine(0.0, &engine);
  HandWrittenFig3Result hand = bench::RunHandWrittenFig3();
  EXPECT_LE(CompareLogs(engine, hand, "cvode"), 1e-6);
  std::printf("  engine: %ld major steps, %ld CVODE steps, %ld RHS, %ld Jacobians, %ld restarts\n",
              engine.major_steps, engine.stats.steps, engine.stats.rhs_evaluations,
              engine.stats.jacobian_evaluations, engine.stats.restarts);
  std::printf("  hand:   %ld major steps, %ld CVODE steps, %ld RHS, %ld Jacobians, %ld restarts\n",
              hand.stats.major_steps, hand.stats.steps, hand.stats.rhs_evaluations,
              hand.stats.jacobian_evaluations, hand.stats.restarts);
  EXPECT_EQ(engine.major_steps, hand.stats.major_steps);
  // Both restart at every hit (u and the noise change at every one).
  EXPECT_EQ(engine.stats.restarts, hand.stats.restarts);
  EXPECT_EQ(engine.stats.steps, hand.stats.steps);
  EXPECT_EQ(engine.stats.rhs_evaluations, hand.stats.rhs_evaluations);
  EXPECT_EQ(engine.stats.jacobian_evaluations, hand.stats.jacobian_evaluations);
}

TEST(HandWrittenFig3, Ode4AgreesWithTheEngineAtEveryHit) {
  EngineRun engine;
  RunEngine(1e-3, &engine);
  HandWrittenFig3Options o;
  o.solver = HandWrittenFig3Options::Solver::kOde4;
  o.h = 1e-3;
  HandWrittenFig3Result hand = bench::RunHandWrittenFig3(o);
  EXPECT_LE(CompareLogs(engine, hand, "ode4"), 1e-6);
  EXPECT_EQ(engine.stats.steps, hand.stats.steps);
  EXPECT_EQ(engine.stats.steps, 20 * 500) << "20 steps of 1 ms per 20 ms interval";
  EXPECT_EQ(engine.stats.rhs_evaluations, hand.stats.rhs_evaluations);
}

TEST(HandWrittenFig3, RunsAgainWithTheSameResult) {
  bench::HandWrittenFig3 sim;
  const HandWrittenFig3Result first = sim.Run();
  const HandWrittenFig3Result& second = sim.Run();
  EXPECT_EQ(first.values, second.values);
  EXPECT_EQ(first.stats.steps, second.stats.steps);
  EXPECT_EQ(first.stats.rhs_evaluations, second.stats.rhs_evaluations);
}

}  // namespace
}  // namespace blockflow
