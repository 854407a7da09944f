// The check every compiled form answers to (docs/compiled.md): a diagram
// run compiled logs what it logs interpreted, bit for bit.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow::testing {

struct CompiledComparison {
  int compiled_calls = 0;
  int interpreted_calls = 0;  // calls the compiled schedule left to the interpreter
  size_t rows = 0;
  std::string failure;  // the run's error, the same both ways ("" when it reached t_end)
};

// Runs `diagram` (a loaded diagram) interpreted and compiled and expects
// equal times and values, bit for bit, and the same stop reason.
inline CompiledComparison ExpectCompiledMatches(const LoadedDiagram& d, const std::string& what) {
  CompiledComparison out;
  MemorySink interpreted, compiled;
  std::string reason[2];
  for (int mode = 0; mode < 2; ++mode) {
    SimulationOptions options = d.options;
    options.compiled = mode == 1;
    Simulator sim(*d.diagram, options);
    MemorySink& sink = mode == 1 ? compiled : interpreted;
    sim.SetLog(d.log_signals, &sink);
    try {
      sim.Run();
    } catch (const SimulationError& e) {
      reason[mode] = e.what();
    }
    if (mode == 1 && d.diagram->num_continuous_states() > 0) {
      EXPECT_NE(sim.compiled(), nullptr) << what << ": no compiled schedule";
      if (sim.compiled()) {
        out.compiled_calls = sim.compiled()->compiled_calls;
        out.interpreted_calls = sim.compiled()->interpreted_calls;
      }
    }
  }
  EXPECT_EQ(reason[0], reason[1]) << what;
  out.failure = reason[0];
  out.rows = interpreted.num_rows();
  EXPECT_EQ(interpreted.num_rows(), compiled.num_rows()) << what;
  EXPECT_EQ(interpreted.values().size(), compiled.values().size()) << what;
  if (interpreted.values().size() != compiled.values().size() || interpreted.num_rows() != compiled.num_rows())
    return out;
  EXPECT_EQ(0, std::memcmp(interpreted.times().data(), compiled.times().data(),
                           interpreted.num_rows() * sizeof(double)))
      << what << ": the times differ";
  for (size_t i = 0; i < interpreted.values().size(); ++i) {
    const double a = interpreted.values()[i], b = compiled.values()[i];
    if (std::memcmp(&a, &b, sizeof a) != 0) {
      ADD_FAILURE() << what << ": row " << i / interpreted.columns().size() << ", column "
                    << interpreted.columns()[i % interpreted.columns().size()] << ": interpreted "
                    << a << ", compiled " << b;
      break;
    }
  }
  return out;
}

inline CompiledComparison ExpectCompiledMatchesYaml(const std::string& yaml, const std::string& what) {
  LoadedDiagram d = LoadDiagramFromString(yaml, what, BuiltinBlockRegistry());
  return ExpectCompiledMatches(d, what);
}

}  // namespace blockflow::testing
