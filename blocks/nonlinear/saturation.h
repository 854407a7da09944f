// saturation: y = clamp(u, lower, upper), per channel.
//
//   u (width)  ->  y (width)
//
//   y = lower   if u < lower
//   y = upper   if u > upper
//   y = u       otherwise
//
// Direct feedthrough; inherits its sample time. Zero crossings at
// u = lower and u = upper: a mode per channel (-1 at lower, 0 linear, +1
// at upper) holds the branch between two crossings, so that in a solver's
// evaluations y = u may pass a limit until the crossing is located.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/saturation.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Saturation final : public Block {
 public:
  // `lower` and `upper` have 1 or `width` values, lower <= upper.
  Saturation(std::string name, std::vector<double> lower, std::vector<double> upper, int width,
             bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  int width_;
  int lower_, upper_;
};

}  // namespace blockflow
