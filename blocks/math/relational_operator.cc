#include "blockflow/blocks/math/relational_operator.h"

#include "blockflow/blocks/kernels/relational_operator.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {
const ParamSpec kOperator{.name = "operator",
                          .type = ParamType::kChoice,
                          .default_value = "\"<=\"",
                          .choices = RelationNames(),
                          .doc = "y = 1 where u1 op u2; quote it in YAML (operator: \">=\")"};
}  // namespace

RelationalOperator::RelationalOperator(std::string name, Relation relation, int width,
                                       bool locate_crossings)
    : Block(std::move(name), "relational_operator"), relation_(relation), width_(width) {
  const int u1 = DeclareInputPort("u1", width);
  const int u2 = DeclareInputPort("u2", width);
  DeclareOutputPort("y", width, {u1, u2});
  if (IsOrdering(relation)) DeclareZeroCrossings(std::vector<int>(width, 0), width, locate_crossings);
}

BlockDescriptor RelationalOperator::Describe() {
  BlockDescriptor d;
  d.type = "relational_operator";
  d.summary = "Compare two signals: 1 where the relation holds, else 0";
  d.equations =
      "y = 1 if u1 op u2 else 0, op one of ==, ~= (or !=), <, <=, >, >= (booleans are the "
      "doubles 0 and 1)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kOperator, ZeroCrossingParam()};
  d.inputs = {{.name = "u1", .width = "width", .doc = "the left operand"},
              {.name = "u2", .width = "width", .doc = "the right operand"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "0 or 1"}};
  return d;
}

std::unique_ptr<Block> RelationalOperator::Make(const BlockArgs& args) {
  return std::make_unique<RelationalOperator>(args.id(), RelationNamed(args.Choice(kOperator.name)),
                                              args.width(), ZeroCrossingLocated(args));
}

void RelationalOperator::CalcOutput(const BlockContext& c, int, double* y) const {
  // == and ~= have no modes: c.mode() is not read.
  kernels::RelationalOperatorOutput(IsOrdering(relation_), relation_ == Relation::kNe, width_, c.mode(),
                                    c.input(0), c.input(1), y);
}

bool RelationalOperator::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/relational_operator.h");
  code.Statement("blockflow::kernels::RelationalOperatorOutput(" + BlockCode::Bool(IsOrdering(relation_)) + ", " +
                 BlockCode::Bool(relation_ == Relation::kNe) + ", " + BlockCode::Int(width_) + ", " + code.mode() +
                 ", " + code.input(0) + ", " + code.input(1) + ", " + code.output(0) + ")");
  return true;
}

void RelationalOperator::CalcZeroCrossings(const BlockContext& c, double* g) const {
  if (!IsOrdering(relation_)) return;  // no functions
  const double* u1 = c.input(0);
  const double* u2 = c.input(1);
  for (int i = 0; i < width_; ++i) g[i] = u1[i] - u2[i];
}

void RelationalOperator::UpdateModes(const BlockContext& c, const int* crossed, double* mode,
                                     double*) const {
  if (!IsOrdering(relation_)) return;  // no modes
  const double* u1 = c.input(0);
  const double* u2 = c.input(1);
  for (int i = 0; i < width_; ++i) {
    if (!crossed) mode[i] = Holds(relation_, u1[i], u2[i]) ? 1.0 : 0.0;
    else if (crossed[i] != 0) mode[i] = ResultAfterCrossing(relation_, crossed[i]);
  }
}

}  // namespace blockflow
