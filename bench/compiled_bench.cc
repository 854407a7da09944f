// What compiling costs (docs/compiled.md): BM_Fig3Compile compiles Figure
// 3's schedule into an empty cache (compile_s: the compiler's time), and
// BM_Fig3StartUp runs `blockflow run` on Figure 3 for 1 ms of simulated
// time as a new process, interpreted and compiled from the cache, in
// alternation: startup_ms is the compiled process's extra wall time (the
// source written, its digest, the library loaded), whose goal is < 10 ms.
#include <benchmark/benchmark.h>

#include <string>

#include "blockflow/bench/bench_util.h"
#include "blockflow/blocks/register.h"
#include "blockflow/engine/compiled.h"
#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/load/loader.h"

namespace blockflow::bench {
namespace {

const std::string kFig3 = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/fig3_smc_leso.yaml";

void BM_Fig3Compile(benchmark::State& state) {
  LoadedDiagram d = LoadDiagram(kFig3, BuiltinBlockRegistry());
  double total = 0.0;
  long long n = 0;
  for (auto _ : state) {
    state.PauseTiming();
    TemporaryDirectory dir("blockflow_bench_cache");
    CompilerSettings settings = CompilerSettings::Default();
    settings.cache_dir = dir.File("cache");
    state.ResumeTiming();
    std::shared_ptr<const CompiledDiagram> c = GetCompiledDiagram(*d.diagram, settings);
    if (!c) {
      state.SkipWithError("Figure 3 could not be compiled");
      return;
    }
    total += c->compile_seconds;
    ++n;
  }
  state.counters["compile_s"] = total / static_cast<double>(n);
}
BENCHMARK(BM_Fig3Compile)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Fig3StartUp(benchmark::State& state) {
  TemporaryDirectory dir("blockflow_bench_startup");
  const std::string out = dir.File("log.csv");
  auto argv = [&](bool compiled) {
    std::vector<std::string> a = {BLOCKFLOW_CLI, "run", kFig3, "--t-end", "0.001", "--quiet", "--out", out};
    if (compiled) a.push_back("--compiled");
    return a;
  };
  if (!RunProgram(argv(true)).ok()) {  // fills the cache
    state.SkipWithError("blockflow run --compiled failed");
    return;
  }
  double interpreted = 0.0, compiled = 0.0;
  long long n = 0;
  for (auto _ : state) {
    for (bool c : {n % 2 == 0, n % 2 != 0}) {
      const Clock::time_point a = Clock::now();
      if (!RunProgram(argv(c)).ok()) {
        state.SkipWithError("blockflow run failed");
        return;
      }
      (c ? compiled : interpreted) += Seconds(a, Clock::now());
    }
    ++n;
  }
  state.counters["interpreted_ms"] = 1e3 * interpreted / static_cast<double>(n);
  state.counters["compiled_ms"] = 1e3 * compiled / static_cast<double>(n);
  state.counters["startup_ms"] = 1e3 * (compiled - interpreted) / static_cast<double>(n);
}
BENCHMARK(BM_Fig3StartUp)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace
}  // namespace blockflow::bench
