// A plugin whose entry point throws after registering one type: loading it
// must fail and add nothing.
#include <stdexcept>

#include "blockflow/blocks/math/gain.h"
#include "blockflow/engine/plugin.h"

BLOCKFLOW_PLUGIN(registry) {
  blockflow::BlockDescriptor d = blockflow::Gain::Describe();
  d.type = "test_half_registered";
  registry.Register(d, &blockflow::Gain::Make);
  throw std::runtime_error("the test plugin cannot find its configuration");
}
