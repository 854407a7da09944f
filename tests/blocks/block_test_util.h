// Helpers for the block tests: load a YAML diagram with the built-in
// blocks, run it into a MemorySink, and catch the error a bad one gives.
//
// Accuracy tests of continuous blocks set a coarse log_dt and tight solver
// tolerances. By default (`restart: on_change`, docs/semantics.md#restarts)
// the simulator restarts CVODE only at a major step where a held output
// changed, so logging steps cost a purely continuous diagram nothing; with
// `restart: always` every major step, logging steps included, restarts it,
// and the global error grows to about 100 times rtol.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow::testing {

inline LoadedDiagram Load(const std::string& yaml) {
  BlockRegistry registry = BuiltinBlockRegistry();
  return LoadDiagramFromString(yaml, "test.yaml", registry);
}

// The log of a complete run of `yaml`.
inline std::unique_ptr<MemorySink> Simulate(const std::string& yaml) {
  LoadedDiagram d = Load(yaml);
  auto sink = std::make_unique<MemorySink>();
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, sink.get());
  sim.Run();
  return sink;
}

// One logged column by name ("plant.y[0]"); throws if it was not logged.
inline std::vector<double> Column(const MemorySink& log, const std::string& name) {
  const int c = log.FindColumn(name);
  if (c < 0) throw std::invalid_argument("no logged column '" + name + "'");
  return log.Column(c);
}

// The error a diagram must produce (an empty one, after a test failure,
// when it loads).
inline InputError LoadError(const std::string& yaml) {
  try {
    Load(yaml);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "the diagram loaded without error:\n" << yaml;
  return InputError({});
}

// The first diagnostic of `kind`, or nullptr (after a test failure). It
// points into `e`: keep the error in a variable while the pointer is used.
inline const Diagnostic* FindDiagnostic(const InputError& e, ErrorKind kind) {
  for (const Diagnostic& d : e.diagnostics())
    if (d.kind == kind) return &d;
  ADD_FAILURE() << "no " << ErrorKindName(kind) << " in:\n" << e.what();
  return nullptr;
}

}  // namespace blockflow::testing
