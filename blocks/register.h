// The built-in block types.
#pragma once

#include "blockflow/engine/registry.h"

namespace blockflow {

// Registers every built-in block type into `registry`.
void RegisterBuiltinBlocks(BlockRegistry& registry);

// A registry holding every built-in block type.
BlockRegistry BuiltinBlockRegistry();

}  // namespace blockflow
