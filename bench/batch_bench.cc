// Evaluations per second of the Figure 3 diagram (10 s, CVODE) through the
// batch runner, with 1 and 2 worker threads: what tuning and Monte Carlo
// studies cost. Compare the two rows' runs per second in one run.
#include <benchmark/benchmark.h>

#include "blockflow/bench/bench_util.h"
#include "blockflow/blocks/register.h"
#include "blockflow/engine/study/batch.h"
#include "blockflow/engine/load/loader.h"

namespace blockflow {
namespace {

void BM_Fig3Evaluations(benchmark::State& state) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagram(std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/fig3_smc_leso.yaml", registry);
  BatchRunner::Options o;
  o.threads = static_cast<int>(state.range(0));
  o.simulation = d.options;
  o.log = d.log_signals;
  BatchRunner runner(*d.diagram, o);
  ParameterRef k = FindParameterRef(*d.diagram, "ctrl.k");
  const size_t batch = 16;  // a tuner's phase: every run different
  size_t next = 0;
  for (auto _ : state) {
    std::vector<RunOutcome> runs = runner.Run(
        next, next + batch, [&](size_t i, Context& c) { SetParameter(c, k, 2.0 + 0.01 * (i % 100)); },
        [](size_t, const MemorySink& s) { return std::vector<double>{s.value(s.num_rows() - 1, 0)}; });
    benchmark::DoNotOptimize(runs);
    next += batch;
  }
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * batch), benchmark::Counter::kIsRate);
  state.counters["threads"] = static_cast<double>(o.threads);
}
BENCHMARK(BM_Fig3Evaluations)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace
}  // namespace blockflow
