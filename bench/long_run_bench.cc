// A long run streams its log (e): Figure 3 for 10^4 s and 10^5 s of
// simulated time (5 * 10^5 and 5 * 10^6 rows of 19 numbers) into a CSV file
// through CsvSink, with ode4 at h = 1 ms (CVODE's restart at every hit
// would make the 10^5 s run take minutes; memory does not depend on the
// solver). rss_MB is the resident memory just before the run, peak_MB its
// peak during the run (VmHWM, reset first through /proc/self/clear_refs):
// peak - rss must not grow with simulated time, since nothing but the
// sink's line buffer and stdio's 64 KiB buffer holds the log. The file is
// removed afterwards.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "blockflow/bench/bench_util.h"
#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow::bench {
namespace {

const std::string kFig3 = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/fig3_smc_leso.yaml";

void BM_Fig3LongRunToCsv(benchmark::State& state) {
  const double t_end = static_cast<double>(state.range(0));
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadOptions lo;
  lo.t_end = t_end;
  LoadedDiagram d = LoadDiagram(kFig3, registry, lo);
  d.options.solver.type = SolverConfig::Type::kOde4;
  d.options.solver.h = 1e-3;
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("blockflow_long_run_" + std::to_string(::getpid()) + ".csv");
  double rss = 0.0, peak = 0.0, seconds = 0.0;
  long long rows = 0;
  SolverStats stats;
  for (auto _ : state) {
    state.PauseTiming();
    {
      CsvSink sink(path.string());
      Simulator sim(*d.diagram, d.options);
      sim.SetLog(d.log_signals, &sink);
      if (!ResetPeakRss()) {
        state.SkipWithError("cannot reset VmHWM through /proc/self/clear_refs");
        break;
      }
      rss = StatusMegabytes("VmRSS");
      state.ResumeTiming();
      const Clock::time_point a = Clock::now();
      sim.Run();
      seconds = Seconds(a, Clock::now());
      state.PauseTiming();
      peak = StatusMegabytes("VmHWM");
      rows = sim.num_major_steps();
      stats = sim.solver_stats();
    }
    state.ResumeTiming();
  }
  const double file_mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
  state.counters["rt_factor"] = t_end / seconds;
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["blocks"] = d.diagram->num_blocks();
  state.counters["rss_MB"] = rss;
  state.counters["peak_MB"] = peak;
  char label[128];
  std::snprintf(label, sizeof label, "ode4; %lld rows, CSV %.0f MB; peak - rss = %.2f MB", rows,
                file_mb, peak - rss);
  state.SetLabel(label);
}
BENCHMARK(BM_Fig3LongRunToCsv)->Arg(10000)->Arg(100000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace blockflow::bench
