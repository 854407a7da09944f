// product: elementwise product and quotient, with the operations written
// as text, one character per input ("**", "*/").
//
//   u0, u1, ... (width each, one per operation)  ->  y (width)
//
//   y = u0 * u1 * ...           ops = "**"  (the default)
//   y = u0 / u1                 ops = "*/"
//   y = 1 / u0                  ops = "/"
//
// '*' multiplies by its input and '/' divides by it, starting from 1. In
// YAML the text must be quoted (ops: "*/"), since a bare '*' starts an alias.
// Division by zero gives an infinite output, which stops the run with the
// block named. Direct feedthrough from every input; inherits its sample time.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/product.h.
#pragma once

#include <string>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Product final : public Block {
 public:
  // `ops` holds '*' and '/' (one per input); a '|' or space is ignored.
  Product(std::string name, const std::string& ops, int width);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  std::vector<bool> divide_;  // per input: divide by it, else multiply
  int width_;
};

}  // namespace blockflow
