// Each solver of docs/solvers.md on the Figure 3 loop (diagrams/
// fig3_smc_leso.yaml, 10 s, 500 restarts at the 50 Hz hits) and on the
// chain of 100 lags (chain_diagram.h, 1 s, 50 restarts, every lag logged):
// its wall time, its work, and its error against a CVODE run at rtol
// 1e-10, atol 1e-12 (computed once per diagram, outside the timed region). Variable-step
// solvers run at rtol 1e-6, atol 1e-8 (the shipped diagram's tolerances),
// fixed-step ones at the h in the row's name.
//
//   err          max |x - x_ref| over every logged column and every hit
//   err_angles   the same over plant.angles only (Figure 3), in rad
//   failed       steps rejected by the error test or the nonlinear solver
//
// BM_Fig3Ode45VersusCvode runs ode45 and today's default (cvode bdf, rtol
// 1e-6) in alternating order in each iteration, as fig3_bench.cc does with
// the hand-written loop: the row's time is ode45's, cvode_ms CVODE's over
// the same iterations, and speedup = cvode / ode45.
//
// BM_TuneEvaluations/<controller>/<solver> runs the tuner's evaluations
// (the eq. 29 objective of diagrams/tuning/<controller>.tune.yaml through a
// BatchRunner, 1 thread, the first tuned parameter swept over its bounds)
// with a solver: runs_per_s, and `objective`, the objective of the shipped
// tuned gains (diagrams/tuned/<controller>.params.yaml) with that solver,
// and obj_diff, its difference from the diagram's own solver's (ode45 at
// rtol 1e-6: the tune files run diagrams/paper/case1_*); failed_runs
// counts the evaluations whose run failed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "blockflow/bench/bench_util.h"
#include "blockflow/bench/chain_diagram.h"
#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"
#include "blockflow/engine/study/batch.h"
#include "blockflow/engine/study/study.h"
#include "blockflow/engine/study/tune.h"

namespace blockflow::bench {
namespace {

const std::string kSource = BLOCKFLOW_SOURCE_DIR;
const std::string kFig3 = kSource + "/diagrams/fig3_smc_leso.yaml";
constexpr int kChainLength = 100;

struct SolverCase {
  const char* name;  // in the row's name
  SolverConfig::Type type;
  double h = 0.0;  // fixed step; 0: variable step at rtol 1e-6, atol 1e-8
};

const SolverCase kCases[] = {
    {"ode45", SolverConfig::Type::kOde45},     {"ode23", SolverConfig::Type::kOde23},
    {"ode78", SolverConfig::Type::kOde78},     {"ode15s", SolverConfig::Type::kOde15s},
    {"ode113", SolverConfig::Type::kOde113},   {"ode23tb", SolverConfig::Type::kOde23tb},
    {"auto", SolverConfig::Type::kAuto},       {"ode3/h:1ms", SolverConfig::Type::kOde3, 1e-3},
    {"ode4/h:1ms", SolverConfig::Type::kOde4, 1e-3}, {"ode4/h:5ms", SolverConfig::Type::kOde4, 5e-3},
    {"ode5/h:1ms", SolverConfig::Type::kOde5, 1e-3}, {"ode5/h:5ms", SolverConfig::Type::kOde5, 5e-3},
    {"ode8/h:5ms", SolverConfig::Type::kOde8, 5e-3},
};

// A case's solver in place of `config`'s; variable step at rtol 1e-6,
// atol 1e-8.
SolverConfig WithSolver(SolverConfig config, const SolverCase& c) {
  config.type = c.type;
  if (c.h > 0.0) {
    config.h = c.h;
  } else {
    config.rtol = 1e-6;
    config.atol = 1e-8;
  }
  return config;
}

SolverConfig Tight(SolverConfig config) {
  config.type = SolverConfig::Type::kOde15s;
  config.rtol = 1e-10;
  config.atol = 1e-12;
  return config;
}

// A diagram to run with any solver, and its log.
struct Problem {
  std::unique_ptr<Diagram> diagram;
  SimulationOptions options;
  std::vector<PortRef> log;
  int angle_columns = 0;  // the first columns that are angles (Figure 3), or 0
};

Problem Fig3Problem() {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagram(kFig3, registry);
  return {std::move(d.diagram), d.options, d.log_signals, 3};
}

Problem ChainProblem() {
  Problem p;
  p.diagram = BuildChain(kChainLength);
  p.options.t_end = 1.0;
  // Every lag: the last one's output is of order t^100 / 100! within 1 s.
  for (int i = 1; i <= kChainLength; ++i)
    p.log.push_back({p.diagram->FindBlock("tf_" + std::to_string(i)), 0});
  return p;
}

struct Errors {
  double all = 0.0, angles = 0.0;
  bool same_hits = true;
};

// Max |run - reference| per column class; the rows must be at the same hits.
Errors Compare(const MemorySink& run, const MemorySink& reference, int angle_columns) {
  Errors e;
  if (run.num_rows() != reference.num_rows() || run.columns() != reference.columns()) {
    e.same_hits = false;
    return e;
  }
  for (size_t r = 0; r < run.num_rows(); ++r) {
    e.same_hits = e.same_hits && run.times()[r] == reference.times()[r];
    for (size_t c = 0; c < run.columns().size(); ++c) {
      const double d = std::fabs(run.value(r, c) - reference.value(r, c));
      e.all = std::max(e.all, d);
      if (static_cast<int>(c) < angle_columns) e.angles = std::max(e.angles, d);
    }
  }
  return e;
}

// The tight run of a problem, made once.
const MemorySink& Reference(const std::string& key, const Problem& p) {
  static std::map<std::string, std::unique_ptr<MemorySink>> cache;
  std::unique_ptr<MemorySink>& sink = cache[key];
  if (!sink) {
    sink = std::make_unique<MemorySink>(1000);
    SimulationOptions o = p.options;
    o.solver = Tight(o.solver);
    Simulator sim(*p.diagram, o);
    sim.SetLog(p.log, sink.get());
    sim.Run();
  }
  return *sink;
}

void SolverRow(benchmark::State& state, const std::string& key, Problem (*make)(),
               const SolverCase& c) {
  const Problem p = make();
  const MemorySink& reference = Reference(key, p);
  SimulationOptions o = p.options;
  o.solver = WithSolver(o.solver, c);
  MemorySink sink(1000);
  SolverStats stats;
  {  // per-run work and the error, from a fresh simulator; also the warm-up
    Simulator first(*p.diagram, o);
    first.SetLog(p.log, &sink);
    first.Run();
    stats = first.solver_stats();
  }
  const Errors e = Compare(sink, reference, p.angle_columns);
  if (!e.same_hits) {
    state.SkipWithError("the run did not log at the reference's hits");
    return;
  }
  Simulator sim(*p.diagram, o);
  sim.SetLog(p.log, &sink);
  for (auto _ : state) {
    sim.Run();
    benchmark::DoNotOptimize(sink.num_rows());
  }
  state.counters["rt_factor"] = benchmark::Counter(o.t_end, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["err"] = e.all;
  if (p.angle_columns > 0) state.counters["err_angles"] = e.angles;
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["jac"] = static_cast<double>(stats.jacobian_evaluations);
  state.counters["failed"] = static_cast<double>(stats.failed_steps);
}

void BM_Fig3Ode45VersusCvode(benchmark::State& state) {
  const Problem p = Fig3Problem();
  const MemorySink& reference = Reference("fig3", p);
  SimulationOptions ode45 = p.options, cvode = p.options;
  ode45.solver = WithSolver(ode45.solver, kCases[0]);
  cvode.solver.type = SolverConfig::Type::kCvode;
  cvode.solver.method = SolverConfig::Method::kBdf;
  cvode.solver.rtol = 1e-6;
  cvode.solver.atol = 1e-8;
  MemorySink ode45_sink(1000), cvode_sink(1000);
  Simulator fast(*p.diagram, ode45), slow(*p.diagram, cvode);
  fast.SetLog(p.log, &ode45_sink);
  slow.SetLog(p.log, &cvode_sink);
  fast.Run();
  slow.Run();
  const Errors ode45_error = Compare(ode45_sink, reference, p.angle_columns);
  const Errors cvode_error = Compare(cvode_sink, reference, p.angle_columns);
  double ode45_total = 0.0, cvode_total = 0.0;
  long long n = 0;
  for (auto _ : state) {
    const bool cvode_first = (n % 2) == 1;
    if (cvode_first) {
      state.PauseTiming();
      const Clock::time_point a = Clock::now();
      slow.Run();
      cvode_total += Seconds(a, Clock::now());
      state.ResumeTiming();
    }
    const Clock::time_point a = Clock::now();
    fast.Run();
    ode45_total += Seconds(a, Clock::now());
    if (!cvode_first) {
      state.PauseTiming();
      const Clock::time_point b = Clock::now();
      slow.Run();
      cvode_total += Seconds(b, Clock::now());
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(ode45_sink.num_rows());
    benchmark::DoNotOptimize(cvode_sink.num_rows());
    ++n;
  }
  state.counters["cvode_ms"] = 1e3 * cvode_total / static_cast<double>(n);
  state.counters["speedup"] = cvode_total / ode45_total;
  state.counters["err_angles"] = ode45_error.angles;
  state.counters["cvode_err_angles"] = cvode_error.angles;
  state.counters["err"] = ode45_error.all;
  state.counters["cvode_err"] = cvode_error.all;
}
BENCHMARK(BM_Fig3Ode45VersusCvode)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The tuner's evaluations of <controller>.tune.yaml with a solver
// (nullptr: the diagram's own, ode45 at rtol 1e-6).
struct TuneProblem {
  TuneSpec spec;
  LoadedDiagram loaded;
  std::unique_ptr<MeasureSet> measures;
};

TuneProblem LoadTuneProblem(const std::string& controller, const SolverCase* c) {
  TuneProblem t;
  t.spec = LoadTuneSpec(kSource + "/diagrams/tuning/" + controller + ".tune.yaml");
  LoadOptions load = t.spec.base.load;
  load.overlay_files.push_back(kSource + "/diagrams/tuned/" + controller + ".params.yaml");
  BlockRegistry registry = BuiltinBlockRegistry();
  t.loaded = LoadDiagram(t.spec.base.diagram, registry, load);
  if (c) t.loaded.options.solver = WithSolver(t.loaded.options.solver, *c);
  t.measures = std::make_unique<MeasureSet>(*t.loaded.diagram, t.spec.objective);
  return t;
}

// The objective at the shipped tuned gains.
double TunedObjective(const TuneProblem& t) {
  MemorySink sink(1000);
  Simulator sim(*t.loaded.diagram, t.loaded.options);
  sim.SetLog(t.measures->log(), &sink);
  sim.Run();
  double sum = 0.0;
  for (double v : t.measures->Evaluate(sink)) sum += v;
  return sum;
}

void TuneEvaluations(benchmark::State& state, const std::string& controller, const SolverCase* c) {
  const TuneProblem t = LoadTuneProblem(controller, c);
  const double objective = TunedObjective(t);
  const double own_objective = TunedObjective(LoadTuneProblem(controller, nullptr));
  BatchRunner::Options o;
  o.threads = 1;
  o.simulation = t.loaded.options;
  o.log = t.measures->log();
  BatchRunner runner(*t.loaded.diagram, o);
  const TuneParameter& swept = t.spec.parameters.at(0);
  ParameterRef ref = FindParameterRef(*t.loaded.diagram, swept.name);
  const size_t batch = 16;  // a tuner's phase: every run different
  size_t next = 0;
  long failed_runs = 0;
  for (auto _ : state) {
    std::vector<RunOutcome> runs = runner.Run(
        next, next + batch,
        [&](size_t i, Context& context) {
          const double at = static_cast<double>(i % 100) / 100.0;
          SetParameter(context, ref, swept.lower + at * (swept.upper - swept.lower));
        },
        [&](size_t, const MemorySink& s) { return t.measures->Evaluate(s); });
    for (const RunOutcome& run : runs) failed_runs += run.ok ? 0 : 1;
    benchmark::DoNotOptimize(runs);
    next += batch;
  }
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * batch), benchmark::Counter::kIsRate);
  state.counters["threads"] = 1;
  state.counters["failed_runs"] = static_cast<double>(failed_runs);
  state.counters["objective"] = objective;
  state.counters["obj_diff"] = objective - own_objective;
}

void RegisterSolverRows() {
  for (const SolverCase& c : kCases) {
    benchmark::RegisterBenchmark((std::string("BM_Fig3Solver/") + c.name).c_str(),
                                 [&c](benchmark::State& s) { SolverRow(s, "fig3", Fig3Problem, c); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(0.5);
    benchmark::RegisterBenchmark((std::string("BM_ChainSolver/") + c.name).c_str(),
                                 [&c](benchmark::State& s) { SolverRow(s, "chain", ChainProblem, c); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(0.5);
  }
  for (const std::string controller : {"smc_leso", "smc_neso", "ladrc"}) {
    benchmark::RegisterBenchmark(("BM_TuneEvaluations/" + controller + "/cvode").c_str(),
                                 [controller](benchmark::State& s) { TuneEvaluations(s, controller, nullptr); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MinTime(2.0);
    for (const SolverCase& c : kCases) {
      const std::string name = c.name;
      if (name != "ode45" && name != "ode4/h:5ms" && name != "ode5/h:5ms") continue;
      benchmark::RegisterBenchmark(("BM_TuneEvaluations/" + controller + "/" + name).c_str(),
                                   [controller, &c](benchmark::State& s) { TuneEvaluations(s, controller, &c); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MinTime(2.0);
    }
  }
}

// Registered before main runs, as BENCHMARK does.
const bool kRegistered = (RegisterSolverRows(), true);

}  // namespace
}  // namespace blockflow::bench
