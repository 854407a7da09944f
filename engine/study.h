// Studies of one diagram run many times: tuning its parameters with the
// artificial bee colony (`blockflow tune`) and sweeping them over a grid or
// a Monte Carlo (`blockflow sweep`). Both are YAML files that name a
// diagram, and both evaluate their runs through a BatchRunner.
//
// A measure is a number computed from one run's log:
//   {itae: plant.angles, reference: ref.y, control: ctrl.u, w1: 1, w2: 0.01}
//       the paper's eq. 29, w1 * integral(t |e|) + w2 * integral(u^2), summed
//       over the channels of the port (or of one column, plant.angles[0]);
//       e = signal - reference. The error is integrated by the trapezoidal
//       rule over the logged samples, the control (held between hits) by
//       its held values;
//   {final: cost.J}
//       the last logged value (summed over the channels of a port): for
//       an `itae` block, whose integral the solver computes;
//   {rms: plant.angles[0], minus: ref.y[0], from: 5, to: 10}
//       ame, std or rms of signal - minus over a window (std by two passes,
//       so that a small spread around a large mean keeps its digits).
// Every measure may have a `weight` (default 1) and, in sweeps, a `name`.
// Signals are read by ParseSignalRef: "x.y[-1]", "x.y[abc]" and "x.y[1"
// are refused, citing the measure.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/abc.h"
#include "engine/batch.h"
#include "engine/diagnostics.h"
#include "engine/loader.h"
#include "engine/registry.h"

namespace blockflow {

struct Measure {
  enum class Kind { kItae, kFinal, kAme, kStd, kRms };
  Kind kind = Kind::kItae;
  std::string name;       // for reports
  std::string signal;     // a port (every channel) or a column
  std::string reference;  // itae, and minus for ame/std/rms (optional)
  std::string control;    // itae (optional)
  double w1 = 1.0, w2 = 0.0, weight = 1.0;
  std::optional<double> from, to;
  SourceLoc loc;
};

// Measures resolved against one diagram's log.
class MeasureSet {
 public:
  // Resolves every signal; throws InputError citing the measure
  // (kBadValue for a text that is not block.port[i], kUnknownPort for a
  // port the diagram lacks or an index beyond its width).
  MeasureSet(const Diagram& diagram, const std::vector<Measure>& measures);
  // The ports the runs must log.
  const std::vector<PortRef>& log() const { return log_; }
  // Each measure's weighted value for one run.
  std::vector<double> Evaluate(const MemorySink& sink) const;

 private:
  struct Columns {
    std::vector<int> signal, reference, control;  // indices into the log's columns
  };
  std::vector<Measure> measures_;
  std::vector<Columns> columns_;
  std::vector<PortRef> log_;
};

// What both study files share: the diagram and how it is overridden.
struct StudyBase {
  std::string file;     // the study file
  std::string name;
  std::string diagram;  // resolved path
  LoadOptions load;
};

// ---------------------------------------------------------------------------
// Tuning.
//
//   file_format: 1
//   name: SMC-LESO on case 1
//   diagram: ../fig3_smc_leso.yaml
//   t_end: 10                      # set:, params: as in diagram tests
//   tune:                          # parameter: [lower, upper]
//     ctrl.k: [0.5, 10]            # every channel
//     ctrl.eta[2]: [0.05, 2]       # one channel
//   objective:                     # a sum of measures
//     - {itae: plant.angles, reference: ref.y, control: ctrl.u, w1: 1, w2: 0.01}
//   scenarios:                     # optional: the objective summed over
//     - {name: nominal}            # variants, each with set: and params:
//     - {name: heavier, set: ["plant.inertia_scale=1.2"]}
//   abc: {colony_size: 20, limit: 0, max_cycles: 30, seed: 1}
// Before the first run, every parameter is checked against the diagram:
// both bounds must be admitted by the parameter's rule (its descriptor's
// constraint; constraints are intervals, so the box between is admitted
// too), and a whole-number parameter (a seed) cannot be tuned: the colony
// searches real numbers. A diagram value outside its bounds is warned of.
//
// The first food source starts at the diagram's own values (clipped to the
// bounds), and the result is never worse than those values: when no
// candidate beats them (a clipped start, a tuned parameter whose entries
// differ), the overlay keeps the diagram's values and says so. An overlay
// is never written when every evaluation failed.
//
// Integers: colony_size even in [4, 10^4], limit and max_cycles in
// [0, 10^9], max_evaluations in [0, 10^12], seed in [0, 2^32).
struct TuneParameter {
  std::string name;
  double lower = 0.0, upper = 0.0;
  SourceLoc loc;  // its entry in the tune file
};

struct TuneScenario {
  std::string name;
  LoadOptions load;  // on top of the study's
};

struct TuneSpec {
  StudyBase base;
  std::vector<TuneParameter> parameters;
  std::vector<Measure> objective;
  std::vector<TuneScenario> scenarios;  // at least one
  AbcOptions abc;
};

struct TuneOutcome {
  // The search; when it was interrupted, its finished cycles and the best
  // point of the evaluations that finished.
  AbcResult abc;
  double before = 0.0;              // the objective at the diagram's own values (NaN: not evaluated)
  std::vector<double> initial;      // those values (entry 0 of a parameter tuned whole)
  // No candidate did better than the diagram's own values: they are the
  // result, and the overlay holds them.
  bool kept_own_values = false;
  long failed_runs = 0;              // evaluations whose run failed (cost infinite)
  double seconds = 0.0;
  int threads = 1;
  int interrupted = 0;               // the signal that stopped the search, or 0
  std::vector<std::string> warnings; // a diagram value outside its bounds, ...

  // The objective of the result (the diagram's own when they were kept).
  double best_cost() const { return kept_own_values ? before : abc.best_cost; }
  // Every evaluation failed (or none finished): there is nothing to write.
  bool nothing_found() const;
};

TuneSpec LoadTuneSpec(const std::string& path);
// Throws InputError for a parameter that cannot be tuned (above). A request
// to stop (engine/interrupt.h) ends the search after the runs in progress:
// the outcome keeps the finished cycles, the best point of the evaluations
// that finished, and `interrupted`.
TuneOutcome RunTune(const TuneSpec& spec, const BlockRegistry& registry, int threads,
                    bool progress = true);
// The files WriteTuneOutputs writes, for `--out-dir dir`: the overlay, the
// history CSV, the plot and its gnuplot script.
std::vector<std::string> TuneOutputPaths(const TuneSpec& spec, const std::string& dir);
// Throws WriteError when one of those files is one of the study's inputs
// (StudyInputs, with the scenarios' overlays).
void RefuseToOverwriteTuneInputs(const TuneSpec& spec, const std::string& dir);
// Writes <dir>/<stem>.params.yaml (the best values as an overlay for
// `blockflow run --params`; when interrupted, the best so far, marked so in
// its comment), <dir>/<stem>.history.csv (cycle, best, mean, evaluations)
// and, when gnuplot is installed, <dir>/<stem>.history.png. The overlay is
// then loaded with the diagram, to prove that it is accepted. Returns the
// paths written, and a note when there is no plot. Throws WriteError for a
// file that cannot be written (or that is one of the study's inputs), and
// std::runtime_error when nothing was found (nothing_found()).
std::vector<std::string> WriteTuneOutputs(const TuneSpec& spec, const TuneOutcome& outcome,
                                          const BlockRegistry& registry, const std::string& dir);
// The gnuplot script of the history plot. Every text in it is a gnuplot
// string literal made by GnuplotString (no command substitution, no macro).
std::string TuneHistoryPlotScript(const std::string& title, const std::string& csv,
                                  const std::string& png);

// The files a study reads: the study file, its diagram and every overlay
// (of the scenarios too); outputs must not be one of them.
std::vector<std::string> StudyInputs(const StudyBase& base,
                                     const std::vector<LoadOptions>& more = {});

// ---------------------------------------------------------------------------
// Sweeps.
//
//   file_format: 1
//   diagram: ../paper/case2.yaml
//   grid:                           # every combination (the product of the axes)...
//     ctrl.k: [1, 2, 3]
//     observer.omega_o: {from: 20, to: 60, count: 3}
//   monte_carlo:                    # ...or `runs` random draws
//     runs: 200
//     seed: 7
//     parameters:
//       plant.inertia_scale: {scale: {uniform: [0, 0.25]}}   # nominal * (1 + U[0, 0.25]) per entry
//       ctrl.eta: {uniform: [0.3, 0.7]}
//       plant.initial_rates[0]: {normal: [0, 0.1]}
//   noise: per_run                  # each run's noise seeds from the seed and the index; or fixed
//   metrics:
//     - {name: rms_roll, rms: plant.angles[0], minus: ref.y[0], from: 2}
//   save_runs: false                # true: one CSV per run, in <summary without .csv>.runs/
//
// Every value a run gets is checked before the first run against the
// parameter's rule (its descriptor's constraint, a whole number): every grid
// value, every Monte Carlo draw of every run of the invocation (they are all
// drawn first) and every run's noise seeds; a refusal is an InputError
// citing the entry (and the run). A whole-number parameter is never drawn
// from a distribution. `uniform: [a, b]` needs a <= b, `normal: [m, s]`
// s >= 0. Integers: runs in [1, kMaxSweepRuns], count in [1,
// kMaxAxisValues], seed in [0, 2^32).
//
// A spec holds at most kMaxSweepRuns runs (a grid's product of its axes
// too); one invocation runs at most kMaxRunsPerInvocation of them, since
// each keeps its summary row in memory: a larger sweep is split with
// `--runs A:B`.
inline constexpr size_t kMaxSweepRuns = 1'000'000'000;
inline constexpr size_t kMaxRunsPerInvocation = 1'000'000;
inline constexpr long long kMaxAxisValues = 1'000'000;

struct SweepAxis {
  std::string name;
  std::vector<double> values;
  SourceLoc loc;  // its entry in the sweep file
};

struct SweepDraw {
  enum class Kind { kUniform, kNormal, kScaleUniform, kScaleNormal };
  std::string name;
  Kind kind = Kind::kUniform;
  double a = 0.0, b = 0.0;
  SourceLoc loc;
};

struct SweepSpec {
  StudyBase base;
  std::vector<SweepAxis> grid;
  std::vector<SweepDraw> draws;
  size_t runs = 0;  // grid: the product of the axes
  std::uint32_t seed = 1;
  bool noise_per_run = true;
  SourceLoc noise_loc;  // the noise: entry, or the file
  std::vector<Measure> metrics;
  bool save_runs = false;  // `blockflow sweep` saves them in <summary>.runs/
};

struct SweepRun {
  size_t index = 0;
  std::uint32_t seed = 0;
  std::vector<double> values;   // one per column of SweepOutcome::parameter_columns
  RunOutcome outcome;           // metrics in outcome.values
};

struct SweepOutcome {
  std::vector<std::string> parameter_columns;  // "plant.inertia_scale[0]", ...
  std::vector<std::string> metric_names;
  // Every run asked for; when interrupted, the finished ones only (ok or
  // failed), in index order.
  std::vector<SweepRun> runs;
  size_t planned = 0;       // runs asked for
  int interrupted = 0;      // the signal that stopped the sweep, or 0
  // The first run CSV (--save-runs) that could not be written: "could not
  // write FILE: reason", and how many could not.
  std::string save_failure;
  size_t save_failures = 0;
  double seconds = 0.0;

  size_t failed() const;
};

SweepSpec LoadSweepSpec(const std::string& path);
// `--runs A:B`: runs [A, B), or from A to the end with "A:"; A and B are
// written with digits only, 0 <= A < B <= runs. Throws InputError
// ("1e3:2e3", "2x:5junk", "-1:3", "5:3", ":3" and "7" are refused).
std::pair<size_t, size_t> ParseRunRange(const std::string& text, size_t runs);
// Runs indices [begin, end) of the sweep (all of it by default). Throws
// InputError for a value a parameter refuses, or more runs than
// kMaxRunsPerInvocation. A request to stop (engine/interrupt.h) ends the
// sweep after the runs in progress: the outcome keeps the finished runs.
SweepOutcome RunSweep(const SweepSpec& spec, const BlockRegistry& registry, int threads,
                      size_t begin = 0, size_t end = SIZE_MAX, bool progress = true,
                      const std::string& runs_dir = "");
// One row per run: run, seed, parameters, metrics, status; an interrupted
// sweep ends with "# stopped: interrupted by SIGINT after N of M runs".
// Written whole (engine/files.h); throws WriteError.
void WriteSweepSummary(const SweepOutcome& outcome, const std::string& path);
// Mean, std (two passes), min, max and the worst run of each metric.
void PrintSweepAggregate(const SweepOutcome& outcome, std::ostream& os);

}  // namespace blockflow
