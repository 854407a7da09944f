// What the studies of one diagram run many times share: tuning its
// parameters with the artificial bee colony (`blockflow tune`,
// engine/study/tune.h) and sweeping them over a grid or a Monte Carlo
// (`blockflow sweep`, engine/study/sweep.h). Both are YAML files that name
// a diagram (StudyBase), both evaluate their runs through a BatchRunner,
// and both reduce a run to measures.
//
// A measure is a number computed from one run's log: one of the measures
// of engine/study/metrics.h (docs/format.md#measures), the same set and
// options as a diagram test's `metric:` expectations, written
//   {KIND: signal, reference: ref.y, from: 2, to: 10, ...}
// with KIND one of max, min, final, overshoot, rise, settling, itae, iae,
// ise, ame, std, rms, chatter, of e = signal - reference (a signal or a
// value; `minus` is the same), summed over the channels of a port (or of
// one column, plant.angles[0]). The step figures take target, initial,
// step_time, band_percent, from_percent, to_percent; chatter period. itae
// also takes the paper's objective (eq. 29):
//   {itae: plant.angles, reference: ref.y, control: ctrl.u, w1: 1, w2: 0.01}
//       w1 * integral(t |e|) + w2 * integral(u^2), the control held
//       between its samples;
// and {final: cost.J} reads an `itae` block's integral, which the solver
// computes.
// Every measure may have a `weight` (default 1) and, in sweeps, a `name`.
// A measure that does not exist for a run (never settles, no sample in its
// window) fails that run, saying why.
// Signals are read by ParseSignalRef: "x.y[-1]", "x.y[abc]" and "x.y[1"
// are refused, citing the measure.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "blockflow/engine/study/abc.h"
#include "blockflow/engine/study/batch.h"
#include "blockflow/engine/study/metrics.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/registry.h"

namespace blockflow {

struct Measure {
  using Kind = MeasureKind;
  Kind kind = Kind::kItae;
  std::string name;       // for reports
  std::string signal;     // a port (every channel) or a column
  std::string reference;  // a signal (optional)
  double reference_value = 0.0;  // when no reference signal
  std::string control;    // itae (optional)
  double w1 = 1.0, w2 = 0.0, weight = 1.0;
  std::optional<double> from, to;
  MeasureOptions options;  // the step figures' and chatter's (its window is from, to)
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

// The files a study reads: the study file, its diagram and every overlay
// (of the scenarios too); outputs must not be one of them.
std::vector<std::string> StudyInputs(const StudyBase& base,
                                     const std::vector<LoadOptions>& more = {});
// What the ranks of an MPI study compare (docs/cluster.md#mpi): the files of
// StudyInputs and the subsystem files the diagram reads, loaded with
// base.load (throws InputError as LoadDiagram does).
std::vector<std::string> StudyFilesRead(const StudyBase& base, const BlockRegistry& registry,
                                        const std::vector<LoadOptions>& more = {});

}  // namespace blockflow
