#include "blocks/register.h"

#include "blocks/constant.h"
#include "blocks/demux.h"
#include "blocks/discrete_state_space.h"
#include "blocks/gain.h"
#include "blocks/integrator.h"
#include "blocks/ladrc.h"
#include "blocks/mux.h"
#include "blocks/product.h"
#include "blocks/ramp.h"
#include "blocks/saturation.h"
#include "blocks/selector.h"
#include "blocks/sine.h"
#include "blocks/smc.h"
#include "blocks/smc_neso.h"
#include "blocks/state_space.h"
#include "blocks/step.h"
#include "blocks/sum.h"
#include "blocks/transfer_function.h"
#include "blocks/unit_delay.h"
#include "blocks/zoh.h"

namespace blockflow {

void RegisterBuiltinBlocks(BlockRegistry& registry) {
  registry.Register(Constant::Describe(), &Constant::Make);
  registry.Register(Demux::Describe(), &Demux::Make);
  registry.Register(DiscreteStateSpace::Describe(), &DiscreteStateSpace::Make);
  registry.Register(Gain::Describe(), &Gain::Make);
  registry.Register(Integrator::Describe(), &Integrator::Make);
  registry.Register(Ladrc::Describe(), &Ladrc::Make);
  registry.Register(Mux::Describe(), &Mux::Make);
  registry.Register(Product::Describe(), &Product::Make);
  registry.Register(Ramp::Describe(), &Ramp::Make);
  registry.Register(Saturation::Describe(), &Saturation::Make);
  registry.Register(Selector::Describe(), &Selector::Make);
  registry.Register(Sine::Describe(), &Sine::Make);
  registry.Register(Smc::Describe(), &Smc::Make);
  registry.Register(SmcNeso::Describe(), &SmcNeso::Make);
  registry.Register(StateSpace::Describe(), &StateSpace::Make);
  registry.Register(Step::Describe(), &Step::Make);
  registry.Register(Sum::Describe(), &Sum::Make);
  registry.Register(TransferFunction::Describe(), &TransferFunction::Make);
  registry.Register(UnitDelay::Describe(), &UnitDelay::Make);
  registry.Register(Zoh::Describe(), &Zoh::Make);
}

BlockRegistry BuiltinBlockRegistry() {
  BlockRegistry registry;
  RegisterBuiltinBlocks(registry);
  return registry;
}

}  // namespace blockflow
