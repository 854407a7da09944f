#include "blockflow/blocks/math/logical_operator.h"

#include <string>
#include <vector>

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

void LogicalOperator::CalcOutput(const BlockContext& c, int, double* y) const {
  for (int i = 0; i < width_; ++i) {
    int true_count = 0;
    for (int k = 0; k < num_inputs_; ++k) true_count += c.input(k)[i] != 0.0 ? 1 : 0;
    bool result = false;
    switch (op_) {
      case Operator::kAnd: result = true_count == num_inputs_; break;
      case Operator::kOr: result = true_count > 0; break;
      case Operator::kNand: result = true_count != num_inputs_; break;
      case Operator::kNor: result = true_count == 0; break;
      case Operator::kXor: result = true_count % 2 == 1; break;
      case Operator::kNot: result = true_count == 0; break;
    }
    y[i] = result ? 1.0 : 0.0;
  }
}

}  // namespace blockflow
