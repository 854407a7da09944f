// smc_neso: the sliding-mode law of the paper's SMC-NESO comparison (eqs.
// A.3-A.4, docs/paper_blocks.md#smc_neso), per channel, discrete.
//
//   z (3*width), r, rdot, rddot (width)  ->  u (width), s (width)
//
//   Theta = z1 - r,   Thetadot = z2 - rdot,   s = c Theta + Thetadot
//   u = (1/b) (-kk s - c Thetadot + rddot - z3)
//
// With a perfect observer the plant Theta'' = b u + f - rddot gives
// s' = -kk s: the sliding variable decays like exp(-kk t), then Theta like
// exp(-c t). u feeds through from z, r, rdot and rddot; s from z, r and
// rdot. Inputs and sample time as in attitude_law.h.
#pragma once

#include <vector>

#include "blockflow/blocks/quadrotor/attitude_law.h"

namespace blockflow {

class SmcNeso final : public AttitudeLaw {
 public:
  // Each gain has 1 value (used for every channel) or `width`; c > 0,
  // kk > 0, b != 0. Throws std::invalid_argument otherwise.
  SmcNeso(std::string name, int width, std::vector<double> c, std::vector<double> kk,
          std::vector<double> b, SampleTime sample_time = SampleTime::Discrete(0.02));

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;

 private:
  int c_, kk_, b_;
};

}  // namespace blockflow
