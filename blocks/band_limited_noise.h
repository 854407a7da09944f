// band_limited_noise: Simulink's band-limited white noise on the portable
// random stream (MODEL.md 2 and 3.3).
//
//   (no inputs)  ->  y (width)
//
// Discrete with period Tn (`sample_time`, default 0.02). At each hit every
// channel draws one standard normal z, channel 0 first, and the output is
// y = sqrt(power / Tn) z, held until the next hit; the value at t = 0 is
// the first draw. The draws come from MT19937 seeded with `seed` (a
// context parameter, so each run of a batch may have its own). The current
// draw is the discrete state; the generator is the block's abstract state,
// advanced by the discrete update.
#pragma once

#include "engine/block.h"
#include "engine/descriptor.h"

namespace blockflow {

class BandLimitedNoise final : public Block {
 public:
  BandLimitedNoise(std::string name, std::vector<double> power, double seed, double period);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                          AbstractState* abstract) const override;
  void SetInitialState(const BlockContext& c, double* x0, double* xd0,
                       AbstractState* abstract) const override;
  std::unique_ptr<AbstractState> AllocateAbstractState() const override;

 private:
  int width_;
  double period_;
  int power_, seed_;
};

}  // namespace blockflow
