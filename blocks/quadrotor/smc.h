// smc: the sliding-mode law of the paper (eqs. 22-26, docs/paper_blocks.md#smc), per
// channel, discrete.
//
//   z (3*width), r, rdot, rddot (width)  ->  u (width), s (width)
//
//   e = z1 - r,   edot = z2 - rdot,   s = k e + edot
//   u = -(1/b) (k edot - rddot + z3) - eta sign(s),    sign(0) = 0
//
// With `switching: sat`, sign(s) becomes sat(s / phi) = clip(s / phi, -1, 1)
// (a boundary layer of half-width phi, which reduces chattering). u feeds
// through from z, r, rdot and rddot; s, logged for the reaching analysis,
// from z, r and rdot. Inputs and sample time as in attitude_law.h.
#pragma once

#include <vector>

#include "blockflow/blocks/quadrotor/attitude_law.h"

namespace blockflow {

class Smc final : public AttitudeLaw {
 public:
  enum class Switching { kSign, kSat };

  // Each gain has 1 value (used for every channel) or `width`; k > 0,
  // eta >= 0, b != 0, phi > 0. Throws std::invalid_argument otherwise.
  Smc(std::string name, int width, std::vector<double> k, std::vector<double> eta,
      std::vector<double> b, Switching switching = Switching::kSign,
      std::vector<double> phi = {0.1}, SampleTime sample_time = SampleTime::Discrete(0.02));

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;

 private:
  Switching switching_;
  int k_, eta_, b_, phi_;
};

}  // namespace blockflow
