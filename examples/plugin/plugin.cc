// The plugin's entry point: blockflow calls it when it loads the library
// (a diagram's `plugins:` entry, or `blockflow run --plugin`), before it
// resolves the diagram's blocks.
#include "blockflow/engine/plugin.h"
#include "super_twisting.h"

BLOCKFLOW_PLUGIN(registry) {
  registry.Register(blockflow_examples::SuperTwisting::Describe(),
                    &blockflow_examples::SuperTwisting::Make);
}
