// The solver restarts at a major step only when a held output changed
// there (docs/semantics.md allows skipping the restart otherwise), unless the
// diagram asks for `restart: always`.
#include <gtest/gtest.h>

#include <cmath>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

struct Result {
  MemorySink sink;
  SolverStats stats;
  long major_steps = 0;
};

Result RunYaml(const std::string& yaml) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagramFromString(yaml, "restart.yaml", registry);
  Result r;
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &r.sink);
  sim.Run();
  r.stats = sim.solver_stats();
  r.major_steps = sim.num_major_steps();
  return r;
}

// y' = 1 - y, y(0) = 0, logged every 10 ms: y = 1 - exp(-t).
std::string Lag(const std::string& restart) {
  return "file_format: 1\nt_end: 5\nsolver: {rtol: 1e-6, atol: 1e-8, restart: " + restart +
         "}\nblocks:\n  one: {type: constant}\n  e: {type: sum, signs: \"+-\"}\n"
         "  y: {type: integrator}\nconnections: [one.y -> e.u0, y.y -> e.u1, e.y -> y.u]\n"
         "log: {signals: [y.y], log_dt: 0.01}\n";
}

double MaxError(const MemorySink& s) {
  double worst = 0.0;
  for (size_t r = 0; r < s.num_rows(); ++r)
    worst = std::max(worst, std::fabs(s.value(r, 0) - (1.0 - std::exp(-s.times()[r]))));
  return worst;
}

TEST(RestartTest, LoggingStepsDoNotRestartTheSolver) {
  Result r = RunYaml(Lag("on_change"));
  EXPECT_EQ(r.major_steps, 501);
  EXPECT_EQ(r.stats.restarts, 1);
  // One uninterrupted integration: the global error stays near rtol.
  EXPECT_LT(MaxError(r.sink), 2e-5);
}

TEST(RestartTest, RestartAlwaysRestartsAtEveryMajorStep) {
  Result always = RunYaml(Lag("always"));
  EXPECT_EQ(always.stats.restarts, 500);  // every step but the last
  Result on_change = RunYaml(Lag("on_change"));
  // Both are right to within the solver's tolerance of each other...
  for (size_t row = 0; row < always.sink.num_rows(); ++row)
    EXPECT_NEAR(always.sink.value(row, 0), on_change.sink.value(row, 0), 2e-4);
  // ...and the uninterrupted run is the cheaper one.
  EXPECT_LT(on_change.stats.rhs_evaluations, always.stats.rhs_evaluations);
}

TEST(RestartTest, AHitThatChangesAHeldOutputRestarts) {
  // The zoh samples a ramp, so its output changes at each of its 10 hits
  // in (0, 1); the 50 Hz zoh of a constant never changes after t = 0.
  Result r = RunYaml(
      "file_format: 1\nt_end: 1\nblocks:\n  one: {type: constant}\n"
      "  ramp: {type: integrator}\n  slow: {type: zoh, sample_time: 0.1}\n"
      "  fast: {type: zoh, sample_time: 0.02}\n  sink: {type: integrator}\n"
      "  total: {type: sum}\n"
      "connections: [one.y -> ramp.u, ramp.y -> slow.u, one.y -> fast.u, slow.y -> total.u0,"
      " fast.y -> total.u1, total.y -> sink.u]\nlog: [sink.y]\n");
  EXPECT_EQ(r.major_steps, 51);
  // t = 0 and the hits at 0.1 ... 0.9 (the step at t_end does not integrate).
  EXPECT_EQ(r.stats.restarts, 10);
  // sink = integral of (1 + ramp sampled at 0.1 s): at t = 1, 1 + sum_k 0.1 * 0.1 k.
  EXPECT_NEAR(r.sink.value(r.sink.num_rows() - 1, 0), 1.0 + 0.01 * 45, 1e-6);
}

}  // namespace
}  // namespace blockflow
