// dot_product: y = sum_i u1[i] u2[i] (Simulink's Dot Product, for real
// signals).
//
//   u1 (width), u2 (width)  ->  y (1)
//
// Direct feedthrough; inherits its sample time.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/dot_product.h.
#pragma once

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class DotProduct final : public Block {
 public:
  DotProduct(std::string name, int width);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  int width_;
};

}  // namespace blockflow
