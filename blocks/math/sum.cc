#include "blockflow/blocks/math/sum.h"

#include <stdexcept>

namespace blockflow {

Sum::Sum(std::string name, const std::string& signs, int width)
    : Block(std::move(name), "sum"), width_(width) {
  for (char s : signs) {
    if (s == '|' || s == ' ') continue;
    if (s != '+' && s != '-')
      throw std::invalid_argument("signs may hold only '+' and '-', got '" + signs + "'");
    signs_.push_back(s == '+' ? 1.0 : -1.0);
  }
  if (signs_.empty()) throw std::invalid_argument("signs must hold at least one '+' or '-'");
  std::vector<int> inputs;
  for (size_t i = 0; i < signs_.size(); ++i)
    inputs.push_back(DeclareInputPort("u" + std::to_string(i), width));
  DeclareOutputPort("y", width, inputs);
}

BlockDescriptor Sum::Describe() {
  BlockDescriptor d;
  d.type = "sum";
  d.summary = "Add and subtract signals";
  d.equations = "y = s0 u0 + s1 u1 + ...   (s_i from signs, e.g. \"+-\": y = u0 - u1)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {{.name = "signs",
               .type = ParamType::kString,
               .default_value = "++",
               .doc = "one '+' or '-' per input"}};
  d.inputs = {{.name = "u0, u1, ...", .width = "width", .doc = "one input per sign"}};
  d.outputs = {{.name = "y", .width = "width"}};
  return d;
}

std::unique_ptr<Block> Sum::Make(const BlockArgs& args) {
  return std::make_unique<Sum>(args.id(), args.String("signs"), args.width());
}

void Sum::CalcOutput(const BlockContext& c, int, double* y) const {
  for (int i = 0; i < width_; ++i) y[i] = 0.0;
  for (size_t k = 0; k < signs_.size(); ++k) {
    const double* u = c.input(static_cast<int>(k));
    const double s = signs_[k];
    for (int i = 0; i < width_; ++i) y[i] += s * u[i];
  }
}

}  // namespace blockflow
