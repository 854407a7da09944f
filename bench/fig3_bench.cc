// The paper's Figure 3 loop (diagrams/fig3_smc_leso.yaml, 10 s) through the
// engine against the same loop written by hand (hand_written_fig3.h), with
// CVODE (a) and with ode4 at h = 1 ms (b). Each iteration runs both, in
// alternating order, so that the ratio is measured side by side on a
// shared, noisy machine. The row's time is the engine's (the hand-written
// run is outside the timed region); `ratio` is engine / hand-written over
// the same iterations; steps, rhs and jac are per run and equal in both
// (tests/bench/hand_written_test.cc).
#include <benchmark/benchmark.h>

#include <limits>

#include "blockflow/bench/bench_util.h"
#include "blockflow/bench/hand_written_fig3.h"
#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow::bench {
namespace {

const std::string kFig3 = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/fig3_smc_leso.yaml";

void Fig3EngineVersusHand(benchmark::State& state, bool ode4, bool compiled = false) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagram(kFig3, registry);
  d.options.compiled = compiled;  // docs/compiled.md
  HandWrittenFig3Options ho;
  if (ode4) {  // the solver override: what `solver: {type: ode4, h: 1e-3}` loads
    d.options.solver.type = SolverConfig::Type::kOde4;
    d.options.solver.h = 1e-3;
    ho.solver = HandWrittenFig3Options::Solver::kOde4;
    ho.h = 1e-3;
  }
  ho.t_end = d.options.t_end;
  MemorySink sink(1000);

  // Per-run solver work, from a fresh simulator (a simulator's statistics
  // add up over its runs); it is also the warm-up.
  SolverStats stats;
  {
    Simulator first(*d.diagram, d.options);
    first.SetLog(d.log_signals, &sink);
    first.Run();
    stats = first.solver_stats();
  }
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &sink);
  sim.Run();  // compiles (or loads) Figure 3 when compiled
  if (compiled && !sim.compiled()) {
    state.SkipWithError("Figure 3 could not be compiled");
    return;
  }
  HandWrittenFig3 hand(ho);
  const HandWrittenFig3Stats hand_stats = hand.Run().stats;
  if (hand_stats.steps != stats.steps || hand_stats.rhs_evaluations != stats.rhs_evaluations) {
    state.SkipWithError("the hand-written loop did not do the engine's solver work");
    return;
  }

  TimeSideBySide(state, d.options.t_end,
                 [&] {
                   sim.Run();
                   benchmark::DoNotOptimize(sink.num_rows());
                 },
                 [&] {
                   hand.Run();
                   benchmark::DoNotOptimize(hand.result().last_row[0]);
                 });
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["jac"] = static_cast<double>(stats.jacobian_evaluations);
  state.counters["blocks"] = d.diagram->num_blocks();
}

void BM_Fig3Cvode(benchmark::State& state) { Fig3EngineVersusHand(state, false); }
void BM_Fig3Ode4(benchmark::State& state) { Fig3EngineVersusHand(state, true); }
void BM_Fig3Cvode_compiled(benchmark::State& state) { Fig3EngineVersusHand(state, false, true); }
void BM_Fig3Ode4_compiled(benchmark::State& state) { Fig3EngineVersusHand(state, true, true); }

BENCHMARK(BM_Fig3Cvode)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Fig3Cvode_compiled)->Name("BM_Fig3Cvode/compiled")->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Fig3Ode4)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Fig3Ode4_compiled)->Name("BM_Fig3Ode4/compiled")->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace blockflow::bench
