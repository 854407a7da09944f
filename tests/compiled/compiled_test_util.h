// The check every compiled form answers to (docs/compiled.md): a diagram
// run compiled logs what it logs interpreted, bit for bit.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/compiled.h"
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

// Expects `compiled`'s log equal to `interpreted`'s, bit for bit.
inline void ExpectSameLog(const MemorySink& interpreted, const MemorySink& compiled, const std::string& what) {
  EXPECT_EQ(interpreted.num_rows(), compiled.num_rows()) << what;
  EXPECT_EQ(interpreted.values().size(), compiled.values().size()) << what;
  if (interpreted.values().size() != compiled.values().size() || interpreted.num_rows() != compiled.num_rows())
    return;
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
}

// Runs `diagram` (a loaded diagram) interpreted, compiled (with the
// parameters that nothing sets inlined), with the library that reads
// every parameter at run time (what `blockflow compile` writes) and
// interpreted through every block's Calc methods, without the batched
// calls (engine/rhs_batch.h), and expects equal times and values, bit for
// bit, and the same stop reason.
inline CompiledComparison ExpectCompiledMatches(const LoadedDiagram& d, const std::string& what) {
  CompiledComparison out;
  constexpr int kModes = 4;
  MemorySink sinks[kModes];
  std::string reason[kModes];
  for (int mode = 0; mode < kModes; ++mode) {
    SimulationOptions options = d.options;
    options.compiled = mode == 1;
    options.batched_calls = mode != 3;
    Simulator sim(*d.diagram, options);
    if (mode == 2) sim.UseCompiled(GetCompiledDiagram(*d.diagram));
    sim.SetLog(d.log_signals, &sinks[mode]);
    try {
      sim.Run();
    } catch (const SimulationError& e) {
      reason[mode] = e.what();
    }
    if ((mode == 1 || mode == 2) && d.diagram->num_continuous_states() > 0) {
      EXPECT_NE(sim.compiled(), nullptr) << what << ": no compiled schedule";
      if (sim.compiled()) {
        if (mode == 2) {
          EXPECT_TRUE(sim.compiled()->inlined.ranges.empty()) << what;
        }
        out.compiled_calls = sim.compiled()->compiled_calls;
        out.interpreted_calls = sim.compiled()->interpreted_calls;
      }
    }
  }
  for (int mode = 1; mode < kModes; ++mode) {
    const std::string how =
        what + (mode == 1 ? " (inlined)" : mode == 2 ? " (parameters at run time)" : " (no batched calls)");
    EXPECT_EQ(reason[0], reason[mode]) << how;
    ExpectSameLog(sinks[0], sinks[mode], how);
  }
  out.failure = reason[0];
  out.rows = sinks[0].num_rows();
  return out;
}

// A diagram of `n` lags tf_0 ... tf_{n-1} in a chain after a sine,
// tf_i = 1 / (tau_step (i + 1) s + 1); `header` holds the file's settings
// (name, t_end, solver, log_dt) and `log` its log list.
inline std::string LagChainYaml(const std::string& header, int n, double tau_step, const std::string& log) {
  std::string yaml = "file_format: 1\n" + header + "blocks:\n  src: {type: sine, frequency: 2}\n";
  std::string wires = "connections:\n  - src.y -> tf_0.u\n";
  for (int i = 0; i < n; ++i) {
    yaml += "  tf_" + std::to_string(i) + ": {type: transfer_function, num: [1], den: [" +
            std::to_string(tau_step * (i + 1)) + ", 1]}\n";
    if (i > 0) wires += "  - tf_" + std::to_string(i - 1) + ".y -> tf_" + std::to_string(i) + ".u\n";
  }
  return yaml + wires + "log: " + log + "\n";
}

// The solver's statistics of a run of `d`, compiled or not.
inline SolverStats RunStats(const LoadedDiagram& d, bool compiled) {
  SimulationOptions options = d.options;
  options.compiled = compiled;
  Simulator sim(*d.diagram, options);
  MemorySink sink;
  sim.SetLog(d.log_signals, &sink);
  sim.Run();
  if (compiled) {
    EXPECT_NE(sim.compiled(), nullptr);
  }
  return sim.solver_stats();
}

inline CompiledComparison ExpectCompiledMatchesYaml(const std::string& yaml, const std::string& what) {
  LoadedDiagram d = LoadDiagramFromString(yaml, what, BuiltinBlockRegistry());
  return ExpectCompiledMatches(d, what);
}

}  // namespace blockflow::testing
