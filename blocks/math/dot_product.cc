#include "blockflow/blocks/math/dot_product.h"

#include "blockflow/blocks/kernels/dot_product.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

DotProduct::DotProduct(std::string name, int width)
    : Block(std::move(name), "dot_product"), width_(width) {
  const int u1 = DeclareInputPort("u1", width);
  const int u2 = DeclareInputPort("u2", width);
  DeclareOutputPort("y", 1, {u1, u2});
}

BlockDescriptor DotProduct::Describe() {
  BlockDescriptor d;
  d.type = "dot_product";
  d.summary = "The dot product of two signals";
  d.equations = "y = sum_i u1[i] u2[i]";
  d.width_rule = WidthRule::kFromInput;
  d.inputs = {{.name = "u1", .width = "width"}, {.name = "u2", .width = "width"}};
  d.outputs = {{.name = "y", .width = "1", .doc = "u1 . u2 (in the product of their units)"}};
  return d;
}

std::unique_ptr<Block> DotProduct::Make(const BlockArgs& args) {
  return std::make_unique<DotProduct>(args.id(), args.width());
}

void DotProduct::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::DotProductOutput(width_, c.input(0), c.input(1), y);
}

bool DotProduct::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/dot_product.h");
  code.Statement("blockflow::kernels::DotProductOutput(" + BlockCode::Int(width_) + ", " + code.input(0) + ", " +
                 code.input(1) + ", " + code.output(0) + ")");
  return true;
}

}  // namespace blockflow
