// What the studies of one diagram run many times share: tuning its
// parameters with the artificial bee colony (`blockflow tune`,
// engine/study/tune.h) and sweeping them over a grid or a Monte Carlo
// (`blockflow sweep`, engine/study/sweep.h). Both are YAML files that name
// a diagram (StudyBase), both evaluate their runs through a BatchRunner,
// and both reduce a run to measures.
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

#include "blockflow/engine/study/abc.h"
#include "blockflow/engine/study/batch.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/registry.h"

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

// The files a study reads: the study file, its diagram and every overlay
// (of the scenarios too); outputs must not be one of them.
std::vector<std::string> StudyInputs(const StudyBase& base,
                                     const std::vector<LoadOptions>& more = {});

}  // namespace blockflow
