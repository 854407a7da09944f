#include "blockflow/blocks/sources/constant.h"

#include <algorithm>

#include "blockflow/blocks/kernels/constant.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kValue{.name = "value",
                       .type = ParamType::kVector,
                       .unit = "any",
                       .default_value = "1",
                       .doc = "the value; a list for a vector"};

}  // namespace

Constant::Constant(std::string name, std::vector<double> value)
    : Block(std::move(name), "constant"), width_(static_cast<int>(value.size())) {
  value_ = DeclareParameter(kValue, std::move(value));
  DeclareOutputPort("y", width_, /* feedthrough = */ {});
  DeclareSampleTime(SampleTime::Constant());
}

BlockDescriptor Constant::Describe() {
  BlockDescriptor d;
  d.type = "constant";
  d.summary = "A constant signal";
  d.equations = "y = value";
  d.width_rule = WidthRule::kNone;
  d.params = {kValue};
  d.outputs = {{.name = "y", .width = "size of value", .doc = "the value"}};
  return d;
}

std::unique_ptr<Block> Constant::Make(const BlockArgs& args) {
  return std::make_unique<Constant>(args.id(), args.Vector(kValue.name));
}

void Constant::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::ConstantOutput(width_, c.parameter(value_), y);
}

bool Constant::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/constant.h");
  code.Statement("blockflow::kernels::ConstantOutput(" + BlockCode::Int(width_) + ", " + code.parameter(value_) +
                 ", " + code.output(0) + ")");
  return true;
}

}  // namespace blockflow
