#include "blocks/register.h"

#include "blocks/constant.h"
#include "blocks/gain.h"
#include "blocks/integrator.h"
#include "blocks/step.h"
#include "blocks/sum.h"
#include "blocks/zoh.h"

namespace blockflow {

void RegisterBuiltinBlocks(BlockRegistry& registry) {
  registry.Register(Constant::Describe(), &Constant::Make);
  registry.Register(Gain::Describe(), &Gain::Make);
  registry.Register(Integrator::Describe(), &Integrator::Make);
  registry.Register(Step::Describe(), &Step::Make);
  registry.Register(Sum::Describe(), &Sum::Make);
  registry.Register(Zoh::Describe(), &Zoh::Make);
}

BlockRegistry BuiltinBlockRegistry() {
  BlockRegistry registry;
  RegisterBuiltinBlocks(registry);
  return registry;
}

}  // namespace blockflow
