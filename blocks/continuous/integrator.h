// integrator: x' = u, y = x, with optional limits.
//
//   u (width)  ->  y (width), no direct feedthrough
//
// Continuous. With limits, y = clamp(x, lower, upper) and x' = 0 while x is
// at a limit and u pushes it further out (Simulink's limited integrator,
// without zero-crossing location).
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Integrator final : public Block {
 public:
  Integrator(std::string name, std::vector<double> initial, std::vector<double> lower,
             std::vector<double> upper);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDerivatives(const BlockContext& c, double* xdot) const override;

 private:
  int width_;
  int initial_, lower_, upper_;
};

}  // namespace blockflow
