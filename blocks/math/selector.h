// selector: picks entries of its input by 0-based index.
//
//   u (width)  ->  y (size of indices)
//
//   y[j] = u[indices[j]]
//
// Indices may repeat and come in any order. `width` is the input's width
// (else it is taken from the signal that drives u). Direct feedthrough;
// inherits its sample time.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/selector.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Selector final : public Block {
 public:
  // Every index must lie in [0, input_width).
  Selector(std::string name, std::vector<int> indices, int input_width);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  std::vector<int> indices_;
};

}  // namespace blockflow
