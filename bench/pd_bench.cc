// A damped double integrator under a 50 Hz discrete PD (docs/compiled.md's
// second goal), 100 s with ode4 at h = 1 ms, interpreted and compiled, each
// against the same loop written by hand, side by side in every iteration:
//
//   x'' = u - c x',   u_k = kp e_k + kd (e_k - e_{k-1}) / Ts,   e_k = 1 - x(t_k)
//
// The controller is built of discrete blocks (zoh, sums, gains, a unit
// delay); the plant of two integrators, a gain and a sum, which are what
// the solver evaluates.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "blockflow/bench/bench_util.h"
#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow::bench {
namespace {

constexpr double kTs = 0.02, kKp = 4.0, kKdOverTs = 2.5 / kTs, kDamping = 0.5, kTEnd = 100.0, kH = 1e-3;

const std::string kPd = R"(
file_format: 1
name: pd_double_integrator
t_end: 100
solver: {type: ode4, h: 1e-3}
blocks:
  ref:   {type: constant, value: 1}
  meas:  {type: zoh, sample_time: 0.02}
  err:   {type: sum, signs: "+-"}
  prev:  {type: unit_delay, sample_time: 0.02}
  diff:  {type: sum, signs: "+-"}
  p:     {type: gain, k: 4}
  d:     {type: gain, k: 125}
  law:   {type: sum, signs: "++"}
  force: {type: sum, signs: "+-"}
  damp:  {type: gain, k: 0.5}
  v:     {type: integrator}
  x:     {type: integrator}
connections:
  - x.y -> meas.u
  - ref.y -> err.u0
  - meas.y -> err.u1
  - err.y -> prev.u
  - err.y -> diff.u0
  - prev.y -> diff.u1
  - err.y -> p.u
  - diff.y -> d.u
  - p.y -> law.u0
  - d.y -> law.u1
  - law.y -> force.u0
  - damp.y -> force.u1
  - v.y -> damp.u
  - force.y -> v.u
  - v.y -> x.u
log: [x.y]
)";

// The loop by hand: the PD at each hit, RK4 between hits. The gains come
// in as arguments the caller hides from the optimiser, which would
// otherwise compute the whole run while compiling.
double HandWrittenPd(double kKp, double kKdOverTs, double kDamping) {
  double x = 0.0, v = 0.0, e_prev = 0.0, last = 0.0;
  for (long long k = 0;; ++k) {
    const double t = static_cast<double>(k) * kTs;
    const double e = 1.0 - x;
    const double u = kKp * e + kKdOverTs * (e - e_prev);
    e_prev = e;
    last = x;
    if (t >= kTEnd - 1e-9) break;
    const double span = std::min(kTEnd, static_cast<double>(k + 1) * kTs) - t;
    const long steps = std::max(1L, static_cast<long>(std::ceil(span / kH - 1e-9)));
    const double h = span / static_cast<double>(steps);
    for (long s = 0; s < steps; ++s) {
      const double k1x = v, k1v = u - kDamping * v;
      const double k2x = v + 0.5 * h * k1v, k2v = u - kDamping * (v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v, k3v = u - kDamping * (v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = u - kDamping * (v + h * k3v);
      x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
  }
  return last;
}

void Pd(benchmark::State& state, bool compiled) {
  LoadedDiagram d = LoadDiagramFromString(kPd, "pd.yaml", BuiltinBlockRegistry());
  d.options.compiled = compiled;
  MemorySink sink(6000);
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &sink);
  sim.Run();  // compiles (or loads) the diagram when compiled
  if (compiled && !sim.compiled()) {
    state.SkipWithError("the diagram could not be compiled");
    return;
  }
  const SolverStats stats = sim.solver_stats();
  const double engine_last = sink.value(sink.num_rows() - 1, 0);
  // Read through volatile (benchmark::DoNotOptimize on a double lvalue
  // zeroes it with this GCC and Debian's Google Benchmark 1.7).
  volatile double gains[3] = {kKp, kKdOverTs, kDamping};
  const double kp = gains[0], kd = gains[1], c = gains[2];
  if (std::fabs(engine_last - HandWrittenPd(kp, kd, c)) > 1e-9) {
    state.SkipWithError("the hand-written loop does not agree with the engine");
    return;
  }
  TimeSideBySide(state, kTEnd, [&] { sim.Run(); },
                 [&] { benchmark::DoNotOptimize(HandWrittenPd(gains[0], gains[1], gains[2])); });  // read afresh
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["blocks"] = d.diagram->num_blocks();
}

void BM_DiscretePd(benchmark::State& state) { Pd(state, false); }
void BM_DiscretePdCompiled(benchmark::State& state) { Pd(state, true); }
BENCHMARK(BM_DiscretePd)->Name("BM_DiscretePd/interpreted")->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_DiscretePdCompiled)->Name("BM_DiscretePd/compiled")->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace blockflow::bench
