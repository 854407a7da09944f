#include "blockflow/blocks/math/product.h"

#include <stdexcept>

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
  for (int i = 0; i < width_; ++i) y[i] = 1.0;
  for (size_t k = 0; k < divide_.size(); ++k) {
    const double* u = c.input(static_cast<int>(k));
    if (divide_[k]) {
      for (int i = 0; i < width_; ++i) y[i] /= u[i];
    } else {
      for (int i = 0; i < width_; ++i) y[i] *= u[i];
    }
  }
}

}  // namespace blockflow
