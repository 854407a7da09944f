// backlash: play between an input and its output, per channel (Simulink's
// Backlash, sampled).
//
//   u (width)  ->  y (width)
//
//   y[k] = clamp(y[k-1], u[k] - width/2, u[k] + width/2),   y[-1] = initial
//
// Disengaged while u stays within half the deadband of the last output
// (y holds); engaged once it has moved half the deadband past it, and the
// output then follows the input at that distance (y = u - deadband/2
// driving up, u + deadband/2 driving down). Discrete with period
// `sample_time` or inherited from one discrete rate; the discrete state is
// y[k-1]. Direct feedthrough. The engine offers a continuous block no
// state kept from one major step to the next, so a continuous input is
// sampled: give the block a period (Simulink's continuous Backlash has no
// counterpart here).
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Backlash final : public Block {
 public:
  // `deadband` (each >= 0) and `initial` have 1 or `width` values.
  Backlash(std::string name, std::vector<double> deadband, std::vector<double> initial, int width,
           SampleTime sample_time);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                          AbstractState* abstract) const override;

 private:
  int width_;
  int deadband_, initial_;
};

}  // namespace blockflow
