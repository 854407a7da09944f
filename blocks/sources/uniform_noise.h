// uniform_noise: a disturbance uniform in [-amplitude, amplitude], held
// between hits, on the portable random stream (docs/semantics.md#random-streams).
//
//   (no inputs)  ->  y (width)
//
// Discrete with period `sample_time` (default 0.02, 50 Hz). At each hit
// every channel draws one uniform u in [0, 1) (genrand_res53), channel 0
// first, and the output is y = amplitude (2 u - 1); the value at t = 0 is
// the first draw.
#pragma once

#include "blockflow/blocks/sources/random_source.h"

namespace blockflow {

class UniformNoise final : public RandomSource {
 public:
  UniformNoise(std::string name, std::vector<double> amplitude, double seed, double period);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;

 private:
  double Draw(PortableRandom& random) const override { return random.Uniform(); }

  int amplitude_;
};

}  // namespace blockflow
