// Scaling with diagram size (c): a chain of N first-order lags 1/(s+1),
// built in C++ through DiagramBuilder,
//
//   src (step at 0) -> hold (zoh, 50 Hz) -> tf_1 -> tf_2 -> ... -> tf_N
//
// simulated for 1 s with ode4 at h = 1 ms (20 steps per 20 ms interval, 51
// major steps, the last lag logged at each). ns_blk_step is the engine's
// wall time per block per RK4 step (4 right-hand-side evaluations and the
// major-step work shared out): per-block cost should stay flat in N. The
// hand-written reference is the same chain as one loop over a state array
// (x_0' = u - x_0, x_i' = x_{i-1} - x_i) with the same RK4 subdivision, run
// side by side in every iteration.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "blockflow/bench/bench_util.h"
#include "blockflow/bench/chain_diagram.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow::bench {
namespace {

constexpr double kTEnd = 1.0, kH = 1e-3;

// The chain by hand: RK4 on x' = f(x), the hold's value u fixed over each
// 20 ms interval.
class HandWrittenChain {
 public:
  explicit HandWrittenChain(int n) : x_(n), k1_(n), k2_(n), k3_(n), k4_(n), tmp_(n) {}

  double Run() {
    const size_t n = x_.size();
    std::fill(x_.begin(), x_.end(), 0.0);
    double last = 0.0;
    long long k = 0;
    double t = 0.0;
    for (;;) {
      const double u = 1.0;  // the step, sampled at t_k >= 0
      last = x_[n - 1];      // the log
      ++k;
      if (t >= kTEnd || std::fabs(t - kTEnd) <= 1e-12) break;
      const double t_next = std::min(kTEnd, static_cast<double>(k) * kChainHold);
      const double span = t_next - t;
      const long steps = std::max(1L, static_cast<long>(std::ceil(span / kH - 1e-9)));
      const double h = span / static_cast<double>(steps);
      for (long s = 0; s < steps; ++s) {
        Derivatives(u, x_.data(), k1_.data());
        for (size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + 0.5 * h * k1_[i];
        Derivatives(u, tmp_.data(), k2_.data());
        for (size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + 0.5 * h * k2_[i];
        Derivatives(u, tmp_.data(), k3_.data());
        for (size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + h * k3_[i];
        Derivatives(u, tmp_.data(), k4_.data());
        for (size_t i = 0; i < n; ++i)
          x_[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
      }
      t = t_next;
    }
    return last;
  }

 private:
  void Derivatives(double u, const double* x, double* xdot) const {
    const size_t n = x_.size();
    xdot[0] = u - x[0];
    for (size_t i = 1; i < n; ++i) xdot[i] = x[i - 1] - x[i];
  }

  std::vector<double> x_, k1_, k2_, k3_, k4_, tmp_;
};

void Chain(benchmark::State& state, int n, bool compiled) {
  std::unique_ptr<Diagram> diagram = BuildChain(n);
  SimulationOptions options;
  options.t_end = kTEnd;
  options.solver.type = SolverConfig::Type::kOde4;
  options.solver.h = kH;
  options.compiled = compiled;  // compiled before the timing, from the cache after the first time
  MemorySink sink(100);
  Simulator sim(*diagram, options);
  sim.SetLog({{diagram->FindBlock("tf_" + std::to_string(n)), 0}}, &sink);
  HandWrittenChain hand(n);
  sim.Run();  // warm-up (compiling or loading the chain when compiled); and the steps of one run
  if (compiled && !sim.compiled()) {
    state.SkipWithError("the chain could not be compiled");
    return;
  }
  const SolverStats stats = sim.solver_stats();
  const double hand_last = hand.Run();
  const double engine_last = sink.value(sink.num_rows() - 1, 0);
  if (std::fabs(engine_last - hand_last) > 1e-12) {
    state.SkipWithError("the hand-written chain does not agree with the engine");
    return;
  }

  const double engine_s = TimeSideBySide(state, kTEnd, [&] { sim.Run(); },
                                         [&] { benchmark::DoNotOptimize(hand.Run()); });
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["blocks"] = diagram->num_blocks();
  state.counters["ns_blk_step"] = 1e9 * engine_s / (static_cast<double>(n) * static_cast<double>(stats.steps));
}

// BM_Chain/N/interpreted and BM_Chain/N/compiled (docs/compiled.md), each
// against the hand-written loop in the same iterations.
const bool kRegistered = [] {
  for (int n : {10, 100, 1000, 10000, 100000}) {
    for (bool compiled : {false, true}) {
      if (n == 100000 && compiled) continue;  // a minute of compiling for one row
      auto* b = benchmark::RegisterBenchmark(
          ("BM_Chain/" + std::to_string(n) + (compiled ? "/compiled" : "/interpreted")).c_str(),
          [n, compiled](benchmark::State& state) { Chain(state, n, compiled); });
      b->Unit(benchmark::kMillisecond);
      if (n <= 1000) b->MinTime(1.0);
      else b->Iterations(n == 10000 ? 3 : 1);
    }
  }
  return true;
}();

}  // namespace
}  // namespace blockflow::bench
