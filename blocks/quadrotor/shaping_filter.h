// shaping_filter: the Gauss-Markov wind gust of the paper's eq. 2
// (docs/paper_blocks.md#shaping_filter), per channel
//
//   d' = -d / tau_s + rho q,     d(0) = d0
//
//   q (width)  ->  d (width), no direct feedthrough; continuous.
//
// Driven by white noise of power P (band_limited_noise), the stationary
// variance of d is rho^2 P tau_s / 2. The kernel is blocks/kernels/shaping_filter.h.
#pragma once

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class ShapingFilter final : public Block {
 public:
  ShapingFilter(std::string name, std::vector<double> tau_s, std::vector<double> rho,
                std::vector<double> d0);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDerivatives(const BlockContext& c, double* xdot) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  bool EmitDerivatives(BlockCode& code) const override;

 private:
  int width_;
  int tau_s_, rho_, d0_;
};

}  // namespace blockflow
