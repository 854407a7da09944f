// constant: y = value.
//
//   (no inputs)  ->  y (size of value)
//
// Sample time: constant (computed once). `value` is a parameter in the
// context, so a run may override it.
//
// The kernel is blocks/kernels/constant.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Constant final : public Block {
 public:
  Constant(std::string name, std::vector<double> value);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  int value_;
  int width_;
};

}  // namespace blockflow
