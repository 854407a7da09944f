// Runs of diagrams made of the built-in block types, for GoogleTest cases
// about a diagram (engine/study/diagram_run.h):
//
//   DiagramRun run = BuiltinDiagramRun("diagrams/fig3_smc_leso.yaml");
//   run.Set("ctrl.k", {4.0}).Log("plant.accel");
//   run.Run();
//   std::vector<double> roll = run.Signal("plant.angles[0]");
//
// It lives with the blocks, not in engine/, which knows no block type.
#pragma once

#include <string>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/study/diagram_run.h"

namespace blockflow {

inline DiagramRun BuiltinDiagramRun(const std::string& path, const LoadOptions& options = {}) {
  return DiagramRun(path, BuiltinBlockRegistry(), options);
}

}  // namespace blockflow
