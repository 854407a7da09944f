#include "blockflow/blocks/math/logical_operator.h"

#include <string>
#include <vector>

#include "blockflow/blocks/kernels/logical_operator.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {
const ParamSpec kOperator{.name = "operator",
                          .type = ParamType::kChoice,
                          .default_value = "AND",
                          .choices = {"AND", "OR", "NAND", "NOR", "XOR", "NOT"},
                          .doc = "the logical function (NOT takes one input)"};
const ParamSpec kInputs{.name = "inputs",
                        .type = ParamType::kInt,
                        .constraint = Constraint::Range(1, 1024),
                        .doc = "the number of inputs; when not given 2, and 1 for NOT"};
}  // namespace

LogicalOperator::LogicalOperator(std::string name, Operator op, int num_inputs, int width)
    : Block(std::move(name), "logical_operator"), op_(op), num_inputs_(num_inputs), width_(width) {
  CheckedParameter(kInputs, {static_cast<double>(num_inputs)});
  if (op == Operator::kNot && num_inputs != 1)
    FailParameter(kInputs, ErrorKind::kOutOfRange, "NOT takes 1 input, got " + std::to_string(num_inputs));
  std::vector<int> inputs;
  for (int i = 0; i < num_inputs; ++i)
    inputs.push_back(DeclareInputPort("u" + std::to_string(i), width));
  DeclareOutputPort("y", width, inputs);
}

BlockDescriptor LogicalOperator::Describe() {
  BlockDescriptor d;
  d.type = "logical_operator";
  d.summary = "AND, OR, NAND, NOR, XOR or NOT of signals (nonzero is true; y is 0 or 1)";
  d.equations =
      "y = 1 if op(u0 != 0, u1 != 0, ...) else 0: AND all, OR any, NAND not all, NOR none, XOR "
      "an odd number, NOT (one input) u0 == 0";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kOperator, kInputs};
  d.inputs = {{.name = "u0, u1, ...", .width = "width", .doc = "`inputs` inputs; nonzero is true"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "0 or 1"}};
  return d;
}

std::unique_ptr<Block> LogicalOperator::Make(const BlockArgs& args) {
  const std::string name = args.Choice(kOperator.name);
  const Operator op = name == "OR"     ? Operator::kOr
                      : name == "NAND" ? Operator::kNand
                      : name == "NOR"  ? Operator::kNor
                      : name == "XOR"  ? Operator::kXor
                      : name == "NOT"  ? Operator::kNot
                                       : Operator::kAnd;
  // NOT has one input (and is refused more), the others 2 unless told.
  const int inputs = args.Has(kInputs.name) ? args.Int(kInputs.name) : op == Operator::kNot ? 1 : 2;
  return std::make_unique<LogicalOperator>(args.id(), op, inputs, args.width());
}

// The kernel numbers the operators as the enum does.
static_assert(static_cast<int>(LogicalOperator::Operator::kAnd) == kernels::logical_operator::kAnd &&
              static_cast<int>(LogicalOperator::Operator::kOr) == kernels::logical_operator::kOr &&
              static_cast<int>(LogicalOperator::Operator::kNand) == kernels::logical_operator::kNand &&
              static_cast<int>(LogicalOperator::Operator::kNor) == kernels::logical_operator::kNor &&
              static_cast<int>(LogicalOperator::Operator::kXor) == kernels::logical_operator::kXor &&
              static_cast<int>(LogicalOperator::Operator::kNot) == kernels::logical_operator::kNot);

void LogicalOperator::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::LogicalOperatorClear(width_, y);
  for (int k = 0; k < num_inputs_; ++k) kernels::LogicalOperatorCount(width_, c.input(k), y);
  kernels::LogicalOperatorResult(static_cast<int>(op_), num_inputs_, width_, y);
}

bool LogicalOperator::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/logical_operator.h");
  const std::string width = BlockCode::Int(width_);
  code.Statement("blockflow::kernels::LogicalOperatorClear(" + width + ", " + code.output(0) + ")");
  for (int k = 0; k < num_inputs_; ++k)
    code.Statement("blockflow::kernels::LogicalOperatorCount(" + width + ", " + code.input(k) + ", " +
                   code.output(0) + ")");
  code.Statement("blockflow::kernels::LogicalOperatorResult(" + BlockCode::Int(static_cast<int>(op_)) + ", " +
                 BlockCode::Int(num_inputs_) + ", " + width + ", " + code.output(0) + ")");
  return true;
}

}  // namespace blockflow
