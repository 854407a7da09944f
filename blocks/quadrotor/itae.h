// itae: the paper's cost, eq. 29, integrated by the solver (docs/paper_blocks.md#itae).
//
//   e (width), u (width, optional)  ->  J (1), per_channel (width)
//
//   J = sum over channels of  w1 * integral(t |e_i|) + w2 * integral(u_i^2)
//
// Continuous, with two states per channel (the two integrals); no direct
// feedthrough. `per_channel` gives each channel's share of J. The kernel is
// blocks/kernels/itae.h.
#pragma once

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Itae final : public Block {
 public:
  Itae(std::string name, int width, double w1, double w2);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDerivatives(const BlockContext& c, double* xdot) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  bool EmitDerivatives(BlockCode& code) const override;

 private:
  int width_;
  int w1_, w2_;
};

}  // namespace blockflow
