#include "blockflow/tests/fuzz/fuzz_input.h"

#include <algorithm>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow::fuzz {

Outcome LoadAndRun(const std::string& text, const BlockRegistry& registry) {
  LoadedDiagram loaded;
  // An input must not make the fuzzer dlopen the libraries it names.
  LoadOptions load;
  load.allow_plugins = false;
  try {
    loaded = LoadDiagramFromString(text, "fuzz.yaml", registry, load);
  } catch (const InputError&) {
    return Outcome::kInputError;
  }
  const Diagram& diagram = *loaded.diagram;
  if (diagram.num_blocks() > kMaxSimulatedBlocks ||
      diagram.num_continuous_states() > kMaxSimulatedStates)
    return Outcome::kNotSimulated;

  SimulationOptions options = loaded.options;
  options.t_end = std::min(options.t_end, kMaxTime);
  options.solver.max_num_steps = std::min(options.solver.max_num_steps, kMaxSolverSteps);
  MemorySink sink(/* expected_rows = */ kMaxMajorSteps + 1);
  try {
    Simulator simulator(diagram, options);
    simulator.SetLog(loaded.log_signals, &sink);
    simulator.Initialize();
    for (long step = 0; step < kMaxMajorSteps && simulator.StepOnce(); ++step) {
    }
  } catch (const SimulationError&) {
    return Outcome::kSimulationError;
  }
  return Outcome::kSimulated;
}

}  // namespace blockflow::fuzz
