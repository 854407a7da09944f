// clock: the simulation time (Simulink's Clock).
//
//   (no inputs)  ->  y (1)
//
//   y = t
//
// Continuous: computed at every solver evaluation, so that an integrator
// of it gives t^2/2 exactly. `digital_clock` is the sampled one.
//
// The kernel is blocks/kernels/clock.h.
#pragma once

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Clock final : public Block {
 public:
  explicit Clock(std::string name);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
};

}  // namespace blockflow
