// The blockflow program, given the blocks it knows: parses the command line
// (engine/cli/main.cc lists the commands), runs the command chosen, and
// returns the exit code (0 done, 1 a failure or a write that failed, 2 bad
// input, 128 + the signal when interrupted). The `main` of the program
// (blocks/blockflow_main.cc) hands it the built-in library, so that nothing
// in engine/ names the blocks (docs/layout.md).
#pragma once

#include "blockflow/engine/registry.h"

namespace blockflow {

int BlockflowMain(int argc, char** argv, BlockRegistry registry);

}  // namespace blockflow
