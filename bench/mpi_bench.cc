// An MPI sweep's scaling (docs/cluster.md#mpi): the paper's Case 2 Monte
// Carlo (200 runs of Figure 3 under SMC-LESO, case2_smc_leso.sweep.yaml)
// run by `mpirun -np N blockflow sweep` for N = 1, 2 and 4 ranks, each
// iteration timed side by side with one process of the machine's threads
// (the row's reference: ratio = the ranks' time over one process's). Both
// are whole programs as a user waits for them: start, MPI's start, the
// runs, the summary. Each rank's threads are the machine's cores shared
// by its ranks; on the 2-core development machine N = 4 is oversubscribed,
// a check that the sharing holds, not a speedup. The summaries are
// compared once: a row whose bytes differ is an error, not a time.
// Registered only where the MPI module was built and mpirun is on PATH.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "blockflow/bench/bench_util.h"
#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"

namespace blockflow::bench {
namespace {

namespace fs = std::filesystem;

const std::string kSweep = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/paper/case2_smc_leso.sweep.yaml";

bool Run(const std::vector<std::string>& argv) { return RunProgram(argv).exit_code == 0; }

std::vector<std::string> Sweep(const std::string& out) { return {BLOCKFLOW_CLI, "sweep", kSweep, "-q", "--out", out}; }

std::vector<std::string> OnRanks(int ranks, const std::string& out) {
  std::vector<std::string> argv = {"mpirun", "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(ranks)};
  for (const std::string& a : Sweep(out)) argv.push_back(a);
  return argv;
}

void Case2OnRanks(benchmark::State& state, int ranks) {
  TemporaryDirectory dir("blockflow_mpi_bench");
  const std::string one = dir.File("one.csv"), mpi = dir.File("mpi.csv");
  if (!Run(Sweep(one)) || !Run(OnRanks(ranks, mpi))) {
    state.SkipWithError("the sweep did not run");
    return;
  }
  if (ReadRegularFile(one, 1 << 24).text != ReadRegularFile(mpi, 1 << 24).text) {
    state.SkipWithError("the ranks' summary is not the one process's");
    return;
  }
  bool ok = true;
  TimeSideBySide(state, 0.0, [&] { ok = Run(OnRanks(ranks, mpi)) && ok; }, [&] { ok = Run(Sweep(one)) && ok; });
  if (!ok) state.SkipWithError("a sweep failed");
  state.counters.erase("rt_factor");
  state.counters["ranks"] = ranks;
  state.counters["runs"] = 200;
}

const bool registered = [] {
  const fs::path module = fs::path(BLOCKFLOW_LIBRARY_DIR) / "libblockflow_mpi.so";
  if (!fs::exists(module) || !HaveProgram("mpirun")) return false;
  for (int ranks : {1, 2, 4})
    benchmark::RegisterBenchmark(("BM_Case2Mpi/ranks:" + std::to_string(ranks)).c_str(),
                                 [ranks](benchmark::State& s) { Case2OnRanks(s, ranks); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(4);
  return true;
}();

}  // namespace
}  // namespace blockflow::bench
