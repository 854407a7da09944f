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
//       ame, std or rms of signal - minus over a window.
// Every measure may have a `weight` (default 1) and, in sweeps, a `name`.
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
  // Resolves every signal; throws InputError citing the measure.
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
// The first food source starts at the diagram's own values, so the tuned
// objective is never worse than theirs.
struct TuneParameter {
  std::string name;
  double lower = 0.0, upper = 0.0;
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
  AbcResult abc;
  double before = 0.0;              // the objective at the diagram's own values
  std::vector<double> initial;      // those values
  long failed_runs = 0;              // evaluations whose run failed (cost infinite)
  double seconds = 0.0;
  int threads = 1;
};

TuneSpec LoadTuneSpec(const std::string& path);
TuneOutcome RunTune(const TuneSpec& spec, const BlockRegistry& registry, int threads,
                    bool progress = true);
// Writes <dir>/<stem>.params.yaml (the best values as an overlay for
// `blockflow run --params`), <dir>/<stem>.history.csv (cycle, best, mean,
// evaluations) and, when gnuplot is installed, <dir>/<stem>.history.png.
// Returns the paths written, and a note when there is no plot.
std::vector<std::string> WriteTuneOutputs(const TuneSpec& spec, const TuneOutcome& outcome,
                                          const BlockRegistry& registry, const std::string& dir);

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
//   save_runs: false                # true: one CSV per run next to the summary
struct SweepAxis {
  std::string name;
  std::vector<double> values;
};

struct SweepDraw {
  enum class Kind { kUniform, kNormal, kScaleUniform, kScaleNormal };
  std::string name;
  Kind kind = Kind::kUniform;
  double a = 0.0, b = 0.0;
};

struct SweepSpec {
  StudyBase base;
  std::vector<SweepAxis> grid;
  std::vector<SweepDraw> draws;
  size_t runs = 0;  // grid: the product of the axes
  std::uint32_t seed = 1;
  bool noise_per_run = true;
  std::vector<Measure> metrics;
  bool save_runs = false;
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
  std::vector<SweepRun> runs;
  double seconds = 0.0;
};

SweepSpec LoadSweepSpec(const std::string& path);
// Runs indices [begin, end) of the sweep (all of it by default).
SweepOutcome RunSweep(const SweepSpec& spec, const BlockRegistry& registry, int threads,
                      size_t begin = 0, size_t end = SIZE_MAX, bool progress = true,
                      const std::string& runs_dir = "");
// One row per run: run, seed, parameters, metrics, status.
void WriteSweepSummary(const SweepOutcome& outcome, const std::string& path);
// Mean, std, min, max and the worst run of each metric.
void PrintSweepAggregate(const SweepOutcome& outcome, std::ostream& os);

}  // namespace blockflow
