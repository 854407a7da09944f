#include "blockflow/blocks/math/compare_to_constant.h"

#include "blockflow/blocks/kernels/compare_to_constant.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {
const ParamSpec kOperator{.name = "operator",
                          .type = ParamType::kChoice,
                          .default_value = "\"<=\"",
                          .choices = RelationNames(),
                          .doc = "y = 1 where u op constant; quote it in YAML (operator: \">=\")"};
const ParamSpec kConstant{.name = "constant",
                          .type = ParamType::kChannels,
                          .unit = "any",
                          .default_value = "3",
                          .doc = "the value compared with (Simulink's default, 3)"};
}  // namespace

CompareToConstant::CompareToConstant(std::string name, Relation relation,
                                     std::vector<double> constant, int width,
                                     bool locate_crossings)
    : Block(std::move(name), "compare_to_constant"), relation_(relation), width_(width) {
  constant_ = DeclareParameter(kConstant, std::move(constant), width);
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
  if (IsOrdering(relation)) DeclareZeroCrossings(std::vector<int>(width, 0), width, locate_crossings);
}

BlockDescriptor CompareToConstant::Describe() {
  BlockDescriptor d;
  d.type = "compare_to_constant";
  d.summary = "Compare a signal with a constant: 1 where the relation holds, else 0";
  d.equations =
      "y = 1 if u op constant else 0, op one of ==, ~= (or !=), <, <=, >, >= (booleans are the "
      "doubles 0 and 1)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kOperator, kConstant, ZeroCrossingParam()};
  d.inputs = {{.name = "u", .width = "width"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "0 or 1"}};
  return d;
}

std::unique_ptr<Block> CompareToConstant::Make(const BlockArgs& args) {
  return std::make_unique<CompareToConstant>(args.id(), RelationNamed(args.Choice(kOperator.name)),
                                             args.Channels(kConstant.name), args.width(),
                                             ZeroCrossingLocated(args));
}

void CompareToConstant::CalcOutput(const BlockContext& c, int, double* y) const {
  // == and ~= have no modes: c.mode() is not read.
  kernels::CompareToConstantOutput(IsOrdering(relation_), relation_ == Relation::kNe, width_,
                                   c.parameter(constant_), c.mode(), c.input(0), y);
}

bool CompareToConstant::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/compare_to_constant.h");
  code.Statement("blockflow::kernels::CompareToConstantOutput(" + BlockCode::Bool(IsOrdering(relation_)) + ", " +
                 BlockCode::Bool(relation_ == Relation::kNe) + ", " + BlockCode::Int(width_) + ", " +
                 code.parameter(constant_) + ", " + code.mode() + ", " + code.input(0) + ", " + code.output(0) +
                 ")");
  return true;
}

void CompareToConstant::CalcZeroCrossings(const BlockContext& c, double* g) const {
  if (!IsOrdering(relation_)) return;  // no functions
  const double* u = c.input(0);
  const double* constant = c.parameter(constant_);
  for (int i = 0; i < width_; ++i) g[i] = u[i] - constant[i];
}

void CompareToConstant::UpdateModes(const BlockContext& c, const int* crossed, double* mode,
                                    double*) const {
  if (!IsOrdering(relation_)) return;  // no modes
  const double* u = c.input(0);
  const double* constant = c.parameter(constant_);
  for (int i = 0; i < width_; ++i) {
    if (!crossed) mode[i] = Holds(relation_, u[i], constant[i]) ? 1.0 : 0.0;
    else if (crossed[i] != 0) mode[i] = ResultAfterCrossing(relation_, crossed[i]);
  }
}

}  // namespace blockflow
