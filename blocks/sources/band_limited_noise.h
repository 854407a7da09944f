// band_limited_noise: Simulink's band-limited white noise on the portable
// random stream (docs/semantics.md#random-streams and 3.3).
//
//   (no inputs)  ->  y (width)
//
// Discrete with period Tn (`sample_time`, default 0.02). At each hit every
// channel draws one standard normal z (Box-Muller), channel 0 first, and
// the output is y = sqrt(power / Tn) z, held until the next hit; the value
// at t = 0 is the first draw.
#pragma once

#include "blockflow/blocks/sources/random_source.h"

namespace blockflow {

class BandLimitedNoise final : public RandomSource {
 public:
  BandLimitedNoise(std::string name, std::vector<double> power, double seed, double period);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;

 private:
  double Draw(PortableRandom& random) const override { return random.Normal(); }

  int power_;
};

}  // namespace blockflow
