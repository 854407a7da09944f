// What the benchmarks share: the names of their counters, a wall clock, and
// the process's resident memory.
#pragma once

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace blockflow::bench {

// The counters a benchmark may report; each reports those that apply to
// it, and the table of `make bench` (bench_table.h) says them in words:
//   ratio        engine wall time / hand-written wall time, measured side by side
//   hand_ms      the hand-written run's wall time
//   rt_factor    simulated seconds per wall second (the engine's run)
//   steps, rhs, jac  solver steps, right-hand-side and Jacobian evaluations per run
//   blocks       blocks in the diagram
//   ns_blk_step  engine wall time per block per integration step, in ns
//   rss_MB, peak_MB  resident memory before the run, and its peak during it
//   threads, runs_per_s  the batch runner (batch_bench.cc)
//   err, err_angles  max |x - x_ref| of the logged signals (of the angles)
//                against a tight CVODE run (solvers_bench.cc)
//   failed       rejected solver steps per run
//   cvode_ms, speedup  the CVODE default's time beside ode45's, and their ratio
//   objective, obj_diff, failed_runs  the tuned objective with the row's
//                solver, its difference from CVODE's, failed evaluations

using Clock = std::chrono::steady_clock;
inline double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// A field of /proc/self/status in MB ("VmRSS", "VmHWM"), or -1.
inline double StatusMegabytes(const char* field) {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return -1.0;
  char line[256];
  double kb = -1.0;
  const size_t n = std::strlen(field);
  while (std::fgets(line, sizeof line, f)) {
    if (std::strncmp(line, field, n) == 0 && line[n] == ':') {
      kb = std::strtod(line + n + 1, nullptr);
      break;
    }
  }
  std::fclose(f);
  return kb < 0 ? -1.0 : kb / 1024.0;
}

// Resets the peak resident set size (VmHWM) to the current one (Linux >= 4.0:
// "5" in /proc/self/clear_refs). Returns false when it cannot.
inline bool ResetPeakRss() {
  std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
  if (!f) return false;
  const bool ok = std::fputs("5", f) >= 0;
  return std::fclose(f) == 0 && ok;
}

// Runs `engine` (timed) and `hand` (with the timing paused) once in each
// iteration, in alternating order, so that both meet the same noise, and
// reports ratio, hand_ms and rt_factor (`t_end` simulated seconds a run).
// Returns the engine's wall seconds per run.
template <class Engine, class Hand>
double TimeSideBySide(benchmark::State& state, double t_end, Engine&& engine, Hand&& hand) {
  double engine_total = 0.0, hand_total = 0.0;
  long long n = 0;
  auto time_hand = [&] {
    state.PauseTiming();
    const Clock::time_point b = Clock::now();
    hand();
    hand_total += Seconds(b, Clock::now());
    state.ResumeTiming();
  };
  for (auto _ : state) {
    if (n % 2 == 1) time_hand();
    const Clock::time_point a = Clock::now();
    engine();
    engine_total += Seconds(a, Clock::now());
    if (n % 2 == 0) time_hand();
    ++n;
  }
  const double runs = static_cast<double>(n);
  state.counters["ratio"] = engine_total / hand_total;
  state.counters["hand_ms"] = 1e3 * hand_total / runs;
  state.counters["rt_factor"] = t_end * runs / engine_total;
  return engine_total / runs;
}

}  // namespace blockflow::bench
