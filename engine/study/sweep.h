// Sweeping a diagram's parameters over a grid or a Monte Carlo (`blockflow
// sweep`): the sweep file, the runs, the summary and its statistics.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "blockflow/engine/study/abc.h"
#include "blockflow/engine/study/batch.h"
#include "blockflow/engine/study/study.h"

namespace blockflow {

// A sweep file:
//
//   file_format: 1
//   diagram: ../paper/case2.yaml
//   grid:                           # every combination (the product of the axes)...
//     ctrl.k: [1, 2, 3]
//     Kp: [0.5, 1]                    # a diagram parameter (no dot): DiagramParameters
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
// A name without a dot is a diagram parameter (engine/study/
// diagram_parameters.h): the block parameters it reaches are derived for
// each distinct set of values before the first run, and set into each
// run's context. Every value a run gets is checked before the first run
// against the parameter's rule (its descriptor's constraint, a whole number): every grid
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
  bool save_runs = false;  // `blockflow sweep` saves them in <summary>.runs/, run_N.csv (.mat, .h5)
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
  // A summary written while the sweep still runs (an MPI sweep's
  // checkpoint) ends "# stopped: <this>"; "" for a finished one.
  std::string in_progress;
  // The first run CSV (--save-runs) that could not be written: "could not
  // write FILE: reason", and how many could not.
  std::string save_failure;
  size_t save_failures = 0;
  double seconds = 0.0;

  size_t failed() const;
};

SweepSpec LoadSweepSpec(const std::string& path);
// The same from YAML text (at most 1 MiB); `file` names it in messages, and
// paths in it are relative to its directory ("<dict>": the working directory).
SweepSpec LoadSweepSpecFromString(const std::string& yaml, const std::string& file);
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
                      const std::string& runs_dir = "", const std::string& runs_format = "csv");
// `blockflow sweep merge` (docs/cluster.md): the summaries of
// shards of the sweep (each a CSV summary written by `--runs A:B`) joined
// into the summary of runs [begin, end) (all of them by default), which
// WriteSweepSummary writes as one invocation of those runs would, byte for
// byte. Every shard's header must be the sweep's, and each row's index,
// seed and parameter values what the sweep gives that run (a shard of
// another sweep or seed is refused); every run must be in exactly one
// shard. A shard is read whole, at most kMaxShardBytes; the merge holds at
// most kMaxRunsPerInvocation runs. Throws InputError citing shard:line.
inline constexpr size_t kMaxShardBytes = size_t{1} << 30;
SweepOutcome MergeSweepShards(const SweepSpec& spec, const BlockRegistry& registry,
                              const std::vector<std::string>& shards, size_t begin = 0, size_t end = SIZE_MAX);
// One sweep's runs [begin, end), set up once: the diagram loaded, every
// value drawn and checked (as RunSweep does, throwing InputError), ready to
// run in pieces (the chunks of an MPI sweep, engine/study/sweep_ranks.h).
class SweepSession {
 public:
  SweepSession(const SweepSpec& spec, const BlockRegistry& registry, size_t begin, size_t end,
               const std::string& runs_dir = "", const std::string& runs_format = "csv");
  ~SweepSession();
  // Runs [a, b), within [begin, end), on `threads`; element i is run a + i.
  // Saves their logs when the session has a runs directory.
  std::vector<RunOutcome> Run(size_t a, size_t b, int threads, const BatchRunner::Progress& progress = nullptr);
  // The runs planned (index, seed, values) and the columns; the caller
  // stores each run's outcome in runs[index - begin].outcome.
  SweepOutcome& outcome();
  // Keeps the finished runs only (an interrupted one is neither a result
  // nor a failure) and records the time.
  void Finish(double seconds);
  // With a runs directory: hands each finished run's log to `handler`
  // (from the batch's threads, one at a time) instead of writing it; and
  // writes a log handed over so, as the session would have.
  void SetLogHandler(std::function<void(size_t index, const MemorySink& log)> handler);
  void SaveLog(size_t index, const MemorySink& log);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
// One row per run: run, seed, parameters, metrics, status; an interrupted
// sweep ends with "# stopped: interrupted by SIGINT after N of M runs".
// In `format` "csv" (the default), or "mat73"/"mat5"/"h5" as
// WriteColumnTable writes them (engine/logs/log_formats.h): a column vector
// per column, NaN for a failed run's metrics, and the status of each run.
// Written whole (engine/files.h); throws WriteError.
void WriteSweepSummary(const SweepOutcome& outcome, const std::string& path, const std::string& format = "csv");
// The formats of a sweep's summary `out` (by its extension) and of its
// saved runs (`format`, else the summary's), as CheckLogFormat gives them:
// an InputError for one this build cannot write, before any run. A .mat
// summary takes the MAT version `format` names (mat5 for scipy).
struct SweepFormats {
  std::string summary, runs;
};
SweepFormats CheckSweepFormats(const std::string& out, const std::string& format);
// Mean, std (two passes), min, max and the worst run of each metric; the
// time when the outcome has one (a merge has none).
void PrintSweepAggregate(const SweepOutcome& outcome, std::ostream& os);

}  // namespace blockflow
