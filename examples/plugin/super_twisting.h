// super_twisting: a super-twisting sliding-mode attitude law, per channel,
// discrete; a block type of a plugin (see plugin.cc), with the ports of the
// built-in `smc` law, so that it takes the place of `ctrl` in the Figure 3
// loop.
//
//   z (3*width), r, rdot, rddot (width)  ->  u (width), s (width)
//
//   e = z1 - r,   edot = z2 - rdot,   s = k e + edot
//   u = (1/b) (-k1 |s|^(1/2) sign(s) + v - (k edot - rddot + z3))
//   v[n+1] = v[n] - Ts k2 sign(s[n]),   v[0] = 0,   sign(0) = 0
//
// With z3 the observer's estimate of the lumped disturbance, the sliding
// variable obeys sdot = -k1 |s|^(1/2) sign(s) + v + delta, vdot = -k2
// sign(s), where delta is what the observer misses: the super-twisting
// algorithm drives s and sdot to zero in finite time while |d delta/dt| <
// k2 (roughly; k1 = 1.5 sqrt(k2) is the usual choice), with a control that
// is continuous in s instead of smc's switching term eta sign(s).
//
// v is a discrete state, integrated by forward Euler at the law's hits,
// because the law is discrete (it runs at its sample time, 50 Hz in the
// paper) and so computes nothing between hits. u feeds through from z, r,
// rdot and rddot; s from z, r and rdot.
#pragma once

#include <memory>
#include <vector>

#include "blockflow/blocks/quadrotor/attitude_law.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow_examples {

class SuperTwisting final : public blockflow::AttitudeLaw {
 public:
  // Each gain has 1 value (for every channel) or `width`; k > 0, k1 >= 0,
  // k2 >= 0, b != 0. Throws std::invalid_argument otherwise.
  SuperTwisting(std::string name, int width, std::vector<double> k, std::vector<double> k1,
                std::vector<double> k2, std::vector<double> b,
                blockflow::SampleTime sample_time = blockflow::SampleTime::Discrete(0.02));

  static blockflow::BlockDescriptor Describe();
  static std::unique_ptr<blockflow::Block> Make(const blockflow::BlockArgs& args);

  void CalcOutput(const blockflow::BlockContext& c, int port, double* y) const override;
  void CalcDiscreteUpdate(const blockflow::BlockContext& c, double* v_next,
                          blockflow::AbstractState* abstract) const override;

 private:
  // The sliding variable of channel i.
  double Surface(const blockflow::BlockContext& c, int i) const;

  int k_, k1_, k2_, b_;
  double period_;
};

}  // namespace blockflow_examples
