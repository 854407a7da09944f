#include "blocks/register.h"

#include "blocks/band_limited_noise.h"
#include "blocks/constant.h"
#include "blocks/demux.h"
#include "blocks/discrete_state_space.h"
#include "blocks/gain.h"
#include "blocks/integrator.h"
#include "blocks/itae.h"
#include "blocks/ladrc.h"
#include "blocks/leso.h"
#include "blocks/mixer.h"
#include "blocks/mux.h"
#include "blocks/neso.h"
#include "blocks/piecewise.h"
#include "blocks/product.h"
#include "blocks/quadrotor_attitude.h"
#include "blocks/ramp.h"
#include "blocks/rotors.h"
#include "blocks/saturation.h"
#include "blocks/selector.h"
#include "blocks/shaping_filter.h"
#include "blocks/sine.h"
#include "blocks/smc.h"
#include "blocks/smc_neso.h"
#include "blocks/state_space.h"
#include "blocks/step.h"
#include "blocks/sum.h"
#include "blocks/transfer_function.h"
#include "blocks/uniform_noise.h"
#include "blocks/unit_delay.h"
#include "blocks/zoh.h"

namespace blockflow {

void RegisterBuiltinBlocks(BlockRegistry& registry) {
  registry.Register(BandLimitedNoise::Describe(), &BandLimitedNoise::Make);
  registry.Register(Constant::Describe(), &Constant::Make);
  registry.Register(Demux::Describe(), &Demux::Make);
  registry.Register(DiscreteStateSpace::Describe(), &DiscreteStateSpace::Make);
  registry.Register(Gain::Describe(), &Gain::Make);
  registry.Register(Integrator::Describe(), &Integrator::Make);
  registry.Register(Itae::Describe(), &Itae::Make);
  registry.Register(Ladrc::Describe(), &Ladrc::Make);
  registry.Register(Leso::Describe(), &Leso::Make);
  registry.Register(Mixer::Describe(), &Mixer::Make);
  registry.Register(Mux::Describe(), &Mux::Make);
  registry.Register(Neso::Describe(), &Neso::Make);
  registry.Register(Piecewise::Describe(), &Piecewise::Make);
  registry.Register(Product::Describe(), &Product::Make);
  registry.Register(QuadrotorAttitude::Describe(), &QuadrotorAttitude::Make);
  registry.Register(Ramp::Describe(), &Ramp::Make);
  registry.Register(Rotors::Describe(), &Rotors::Make);
  registry.Register(Saturation::Describe(), &Saturation::Make);
  registry.Register(Selector::Describe(), &Selector::Make);
  registry.Register(ShapingFilter::Describe(), &ShapingFilter::Make);
  registry.Register(Sine::Describe(), &Sine::Make);
  registry.Register(Smc::Describe(), &Smc::Make);
  registry.Register(SmcNeso::Describe(), &SmcNeso::Make);
  registry.Register(StateSpace::Describe(), &StateSpace::Make);
  registry.Register(Step::Describe(), &Step::Make);
  registry.Register(Sum::Describe(), &Sum::Make);
  registry.Register(TransferFunction::Describe(), &TransferFunction::Make);
  registry.Register(UniformNoise::Describe(), &UniformNoise::Make);
  registry.Register(UnitDelay::Describe(), &UnitDelay::Make);
  registry.Register(Zoh::Describe(), &Zoh::Make);
}

BlockRegistry BuiltinBlockRegistry() {
  BlockRegistry registry;
  RegisterBuiltinBlocks(registry);
  return registry;
}

}  // namespace blockflow
