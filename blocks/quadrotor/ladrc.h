// ladrc: linear ADRC, a PD law on the LESO's estimate with disturbance
// rejection (paper eqs. A.5-A.7, docs/paper_blocks.md#ladrc), per channel, discrete.
//
//   z (3*width), r, rdot, rddot (width)  ->  u (width)
//
//   u0 = omega_c^2 (r - z1) - 2 omega_c z2
//   u  = (u0 - z3) / b
//
// With a perfect observer the plant x'' = b u + f becomes
// x'' + 2 omega_c x' + omega_c^2 x = omega_c^2 r: both poles at -omega_c.
// rdot and rddot are declared, as in every law, so that diagrams swap
// laws without rewiring, but unused: u feeds through from z and r only.
// Inputs and sample time as in attitude_law.h.
#pragma once

#include <vector>

#include "blockflow/blocks/quadrotor/attitude_law.h"

namespace blockflow {

class Ladrc final : public AttitudeLaw {
 public:
  // Each gain has 1 value (used for every channel) or `width`;
  // omega_c > 0, b != 0. Throws std::invalid_argument otherwise.
  Ladrc(std::string name, int width, std::vector<double> omega_c, std::vector<double> b,
        SampleTime sample_time = SampleTime::Discrete(0.02));

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;

 private:
  int omega_c_, b_;
};

}  // namespace blockflow
