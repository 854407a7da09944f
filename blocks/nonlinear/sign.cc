#include "blockflow/blocks/nonlinear/sign.h"

#include <algorithm>

#include "blockflow/blocks/kernels/sign.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

SignOrAbs::SignOrAbs(std::string name, Function function, int width, bool locate_crossings)
    : Block(std::move(name), function == Function::kSign ? "sign" : "abs"), function_(function),
      width_(width) {
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
  DeclareZeroCrossings(std::vector<int>(width, 0), width, locate_crossings);
}

namespace {
BlockDescriptor Describe(const char* type, const char* summary, const char* equations) {
  BlockDescriptor d;
  d.type = type;
  d.summary = summary;
  d.equations = equations;
  d.width_rule = WidthRule::kFromInput;
  d.params = {ZeroCrossingParam()};
  d.inputs = {{.name = "u", .width = "width"}};
  d.outputs = {{.name = "y", .width = "width"}};
  return d;
}
}  // namespace

BlockDescriptor SignOrAbs::DescribeSign() {
  return Describe("sign", "The sign of a signal", "y = 1 if u > 0, -1 if u < 0, 0 if u = 0");
}

BlockDescriptor SignOrAbs::DescribeAbs() {
  return Describe("abs", "The absolute value of a signal", "y = |u|");
}

std::unique_ptr<Block> SignOrAbs::MakeSign(const BlockArgs& args) {
  return std::make_unique<SignOrAbs>(args.id(), Function::kSign, args.width(), ZeroCrossingLocated(args));
}

std::unique_ptr<Block> SignOrAbs::MakeAbs(const BlockArgs& args) {
  return std::make_unique<SignOrAbs>(args.id(), Function::kAbs, args.width(), ZeroCrossingLocated(args));
}

void SignOrAbs::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::SignOrAbsOutput(function_ == Function::kSign, width_, c.mode(), c.input(0), y);
}

bool SignOrAbs::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/sign.h");
  code.Statement("blockflow::kernels::SignOrAbsOutput(" + BlockCode::Bool(function_ == Function::kSign) + ", " +
                 BlockCode::Int(width_) + ", " + code.mode() + ", " + code.input(0) + ", " + code.output(0) + ")");
  return true;
}

void SignOrAbs::CalcZeroCrossings(const BlockContext& c, double* g) const {
  std::copy(c.input(0), c.input(0) + width_, g);
}

void SignOrAbs::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  const double* u = c.input(0);
  for (int i = 0; i < width_; ++i) {
    if (!crossed) mode[i] = u[i] > 0.0 ? 1.0 : u[i] < 0.0 ? -1.0 : 0.0;
    else if (crossed[i] != 0) mode[i] = crossed[i];
  }
}

}  // namespace blockflow
