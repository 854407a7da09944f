// Runs one diagram many times: the shared engine of tuning and sweeps.
//
// The diagram is built once and never changes. Each run gets a fresh
// Context with its own parameter overrides (set by a Setup callback), is
// simulated, and is reduced to a few numbers by a Measure callback. Runs
// are spread over worker threads that share nothing mutable: each worker
// owns its context, simulator and log. Results are stored by run index, so
// they do not depend on the number of threads or on scheduling, provided
// Setup and Measure depend only on the index (every random choice comes
// from seeded streams in a fixed order; SeedForRun derives a run's seed).
//
// A run that fails (a solver error, a NaN, an exception in a block or in
// Measure) is recorded with its reason and the batch goes on. A request to
// stop (engine/interrupt.h) stops the runs in progress and every run not yet
// started; they are marked `interrupted`, and the finished ones are kept.
//
// Runs are addressed by index ranges [begin, end), so that a later
// distributed backend can split one batch across machines.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "blockflow/engine/context.h"
#include "blockflow/engine/diagram.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {

// A numeric parameter of a block, whole or one entry: "ctrl.k", "ctrl.k[1]".
struct ParameterRef {
  std::string name;
  int block = -1;
  int param = -1;
  int index = -1;  // -1: every entry
};

// Finds a parameter by name, read by ParseSignalRef ("ctrl.k[-1]",
// "ctrl.k[abc]" and "ctrl.k[1" are refused); throws std::invalid_argument
// saying what is wrong (the text, no block, no such parameter in its
// context, index out of range).
ParameterRef FindParameterRef(const Diagram& diagram, const std::string& name);

// What values the parameter admits (its descriptor's constraint, and
// whether it is a whole number).
const ValueRule& RuleOf(const Diagram& diagram, const ParameterRef& ref);

// Sets a parameter in a context (every entry, or the one entry); throws
// std::invalid_argument for a value its rule refuses.
void SetParameter(Context& context, const ParameterRef& ref, double value);

// Holds the parameter tunable in the runs of `options` (read at run time
// by a compiled schedule, not inlined: SimulationOptions::tunable_parameters),
// for a study that sets it in some of its runs only.
void DeclareTunable(const Diagram& diagram, const ParameterRef& ref, SimulationOptions& options);

// A run's seed from the batch seed and its index (SplitMix64), in [0, 2^32).
std::uint32_t SeedForRun(std::uint64_t batch_seed, std::uint64_t index);

struct RunOutcome {
  bool ok = false;
  // Stopped by a request to stop (Ctrl-C), or never started because of
  // one: neither a result nor a failure.
  bool interrupted = false;
  std::string failure;         // why it failed, when !ok
  std::vector<double> values;  // what Measure returned
};

// Progress, called from the thread that started the batch, at least every
// `interval` seconds and at the end.
struct BatchProgress {
  size_t done = 0, total = 0;
  double seconds = 0.0;
};

class BatchRunner {
 public:
  struct Options {
    int threads = 0;  // 0: all cores
    SimulationOptions simulation;
    std::vector<PortRef> log;  // what Measure reads
    double progress_interval = 0.5;
  };
  // Configures the run's context (parameter overrides, seeds); the context
  // is fresh, with every parameter at the diagram's value.
  using Setup = std::function<void(size_t index, Context& context)>;
  // Reduces a finished run to numbers; may throw to fail the run.
  using Measure = std::function<std::vector<double>(size_t index, const MemorySink& log)>;
  using Progress = std::function<void(const BatchProgress&)>;

  BatchRunner(const Diagram& diagram, Options options);

  int threads() const { return threads_; }

  // Runs indices [begin, end); element i of the result is run begin + i.
  std::vector<RunOutcome> Run(size_t begin, size_t end, const Setup& setup,
                              const Measure& measure, const Progress& progress = nullptr) const;

 private:
  const Diagram& diagram_;
  Options options_;
  int threads_;
};

// A progress reporter for stderr: a bar redrawn in place on a terminal, a
// plain line every few seconds otherwise. `best` may give the best value so
// far for the line (or NaN).
BatchRunner::Progress StderrProgress(const std::string& label,
                                     std::function<double()> best = nullptr);

}  // namespace blockflow
