#include "blockflow/blocks/math/product.h"

#include <stdexcept>

#include "blockflow/blocks/kernels/product.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

Product::Product(std::string name, const std::string& ops, int width)
    : Block(std::move(name), "product"), width_(width) {
  for (char op : ops) {
    if (op == '|' || op == ' ') continue;
    if (op != '*' && op != '/')
      throw std::invalid_argument("ops may hold only '*' and '/', got '" + ops + "'");
    divide_.push_back(op == '/');
  }
  if (divide_.empty()) throw std::invalid_argument("ops must hold at least one '*' or '/'");
  std::vector<int> inputs;
  for (size_t i = 0; i < divide_.size(); ++i)
    inputs.push_back(DeclareInputPort("u" + std::to_string(i), width));
  DeclareOutputPort("y", width, inputs);
}

BlockDescriptor Product::Describe() {
  BlockDescriptor d;
  d.type = "product";
  d.summary = "Multiply and divide signals elementwise";
  d.equations =
      "y = 1 op0 u0 op1 u1 ...  (ops \"**\": y = u0 u1; \"*/\": y = u0 / u1; \"/\": y = 1 / u0)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {{.name = "ops",
               .type = ParamType::kString,
               .default_value = "\"**\"",
               .doc = "one '*' (multiply) or '/' (divide) per input; quote it in YAML"}};
  d.inputs = {{.name = "u0, u1, ...", .width = "width", .doc = "one input per operation"}};
  d.outputs = {{.name = "y", .width = "width"}};
  return d;
}

std::unique_ptr<Block> Product::Make(const BlockArgs& args) {
  return std::make_unique<Product>(args.id(), args.String("ops"), args.width());
}

void Product::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::ProductClear(width_, y);
  for (size_t k = 0; k < divide_.size(); ++k) kernels::ProductApply(width_, divide_[k], c.input(static_cast<int>(k)), y);
}

bool Product::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/product.h");
  const std::string width = BlockCode::Int(width_);
  code.Statement("blockflow::kernels::ProductClear(" + width + ", " + code.output(0) + ")");
  for (size_t k = 0; k < divide_.size(); ++k)
    code.Statement("blockflow::kernels::ProductApply(" + width + ", " + BlockCode::Bool(divide_[k]) + ", " +
                   code.input(static_cast<int>(k)) + ", " + code.output(0) + ")");
  return true;
}

}  // namespace blockflow
