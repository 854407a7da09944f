// Tuning a diagram's parameters with the artificial bee colony (`blockflow
// tune`): the tune file, the search, and the overlay it writes.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "blockflow/engine/study/abc.h"
#include "blockflow/engine/study/batch.h"
#include "blockflow/engine/study/study.h"

namespace blockflow {

// A tune file:
//
//   file_format: 1
//   name: SMC-LESO on case 1
//   diagram: ../fig3_smc_leso.yaml
//   t_end: 10                      # set:, params: as in diagram tests
//   tune:                          # parameter: [lower, upper]
//     ctrl.k: [0.5, 10]            # every channel
//     ctrl.eta[2]: [0.05, 2]       # one channel
//     Kp: [0.1, 5]                 # a diagram parameter (engine/study/diagram_parameters.h)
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
// A diagram parameter's bounds are derived (each with the others at their
// values) and what they give checked against every block parameter they
// reach; a candidate between them that a block parameter refuses fails
// its run. Candidates are derived before each batch, on one thread.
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
// The same from YAML text (at most 1 MiB); `file` names it in messages, and
// paths in it are relative to its directory ("<dict>": the working directory).
TuneSpec LoadTuneSpecFromString(const std::string& yaml, const std::string& file);
// Throws InputError for a parameter that cannot be tuned (above). A request
// to stop (engine/interrupt.h) ends the search after the runs in progress:
// the outcome keeps the finished cycles, the best point of the evaluations
// that finished, and `interrupted`.
class StudyTransport;
// With `ranks` (an MPI job, docs/cluster.md#mpi), every rank runs the same
// search and each cycle's evaluations are shared among them (RunOnRanks):
// the outcome is the same, bit for bit, on every rank and as without.
TuneOutcome RunTune(const TuneSpec& spec, const BlockRegistry& registry, int threads,
                    bool progress = true, StudyTransport* ranks = nullptr);
// What the ranks of an MPI tune compare: StudyFilesRead, with the
// scenarios' overlays.
std::vector<std::string> TuneFilesRead(const TuneSpec& spec, const BlockRegistry& registry);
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
// The command that runs the diagram as the search evaluated it, with the
// overlay `overlay` of the tuned values: `blockflow run DIAGRAM` with the
// study's own --params (before the overlay) and --set texts, each word
// shown on one line and shell-quoted when it needs to be. The overlay's
// comment holds it.
std::string TuneUseCommand(const TuneSpec& spec, const std::string& overlay);
// The gnuplot script of the history plot. Every text in it is a gnuplot
// string literal made by GnuplotString (no command substitution, no macro).
std::string TuneHistoryPlotScript(const std::string& title, const std::string& csv,
                                  const std::string& png);

}  // namespace blockflow
