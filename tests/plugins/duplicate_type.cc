// A plugin that registers `gain`, a built-in type: loading it must fail and
// add nothing, not even its other, new type.
#include "blockflow/blocks/math/gain.h"
#include "blockflow/engine/plugin.h"

BLOCKFLOW_PLUGIN(registry) {
  blockflow::BlockDescriptor fresh = blockflow::Gain::Describe();
  fresh.type = "test_fresh_gain";
  registry.Register(fresh, &blockflow::Gain::Make);
  registry.Register(blockflow::Gain::Describe(), &blockflow::Gain::Make);
}
