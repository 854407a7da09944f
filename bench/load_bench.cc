// Load and build time of a 10,000-block diagram (d): the chain of
// chain_diagram.h (a step, a 50 Hz hold and 9,998 lags 1/(s+1), with 9,999
// connections) as YAML text generated in memory, through
// LoadDiagramFromString (parse, elaborate, construct the blocks, Build);
// and, for the split, the same diagram built in C++ through DiagramBuilder.
#include <benchmark/benchmark.h>

#include <string>

#include "blockflow/bench/bench_util.h"
#include "blockflow/bench/chain_diagram.h"
#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"

namespace blockflow::bench {
namespace {

constexpr int kBlocks = 10000;

void BM_LoadYaml10kBlocks(benchmark::State& state) {
  const std::string yaml = ChainYaml(kBlocks - 2);
  BlockRegistry registry = BuiltinBlockRegistry();
  int blocks = 0;
  for (auto _ : state) {
    LoadedDiagram d = LoadDiagramFromString(yaml, "chain10k.yaml", registry);
    blocks = d.diagram->num_blocks();
    benchmark::DoNotOptimize(d.diagram.get());
    state.PauseTiming();  // not the destruction
    d = LoadedDiagram{};
    state.ResumeTiming();
  }
  state.counters["blocks"] = blocks;
}
BENCHMARK(BM_LoadYaml10kBlocks)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_BuildInCpp10kBlocks(benchmark::State& state) {
  int blocks = 0;
  for (auto _ : state) {
    std::unique_ptr<Diagram> d = BuildChain(kBlocks - 2);
    blocks = d->num_blocks();
    benchmark::DoNotOptimize(d.get());
    state.PauseTiming();
    d.reset();
    state.ResumeTiming();
  }
  state.counters["blocks"] = blocks;
}
BENCHMARK(BM_BuildInCpp10kBlocks)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
}  // namespace blockflow::bench
