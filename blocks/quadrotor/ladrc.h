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
// laws without rewiring, and unused by the paper's law (`feedforward:
// none`): u feeds through from z and r only, so a moving reference is
// tracked with a lag. `feedforward: reference` (not in the paper) is the
// tracking form
//
//   u0 = omega_c^2 (r - z1) + 2 omega_c (rdot - z2) + rddot
//
// whose error e = x - r then obeys e'' + 2 omega_c e' + omega_c^2 e = 0
// for any twice-differentiable r.
// Inputs and sample time as in attitude_law.h.
#pragma once

#include <vector>

#include "blockflow/blocks/quadrotor/attitude_law.h"

namespace blockflow {

class Ladrc final : public AttitudeLaw {
 public:
  // Each gain has 1 value (used for every channel) or `width`;
  // omega_c > 0, b != 0. Throws std::invalid_argument otherwise.
  enum class Feedforward { kNone, kReference };

  Ladrc(std::string name, int width, std::vector<double> omega_c, std::vector<double> b,
        SampleTime sample_time = SampleTime::Discrete(0.02),
        Feedforward feedforward = Feedforward::kNone);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;

 private:
  Feedforward feedforward_;
  int omega_c_, b_;
};

}  // namespace blockflow
