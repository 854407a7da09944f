// saturation: y = clamp(u, lower, upper), per channel.
//
//   u (width)  ->  y (width)
//
//   y = lower   if u < lower
//   y = upper   if u > upper
//   y = u       otherwise
//
// Direct feedthrough; inherits its sample time.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Saturation final : public Block {
 public:
  // `lower` and `upper` have 1 or `width` values, lower <= upper.
  Saturation(std::string name, std::vector<double> lower, std::vector<double> upper, int width);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;

 private:
  int width_;
  int lower_, upper_;
};

}  // namespace blockflow
