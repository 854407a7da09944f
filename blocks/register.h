// The built-in block types.
#pragma once

#include "engine/registry.h"

namespace blockflow {

// Registers every built-in block type into `registry`.
void RegisterBuiltinBlocks(BlockRegistry& registry);

// A registry holding every built-in block type.
BlockRegistry BuiltinBlockRegistry();

}  // namespace blockflow
