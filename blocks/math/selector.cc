#include "blockflow/blocks/math/selector.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "blockflow/blocks/kernels/selector.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

Selector::Selector(std::string name, std::vector<int> indices, int input_width)
    : Block(std::move(name), "selector"), indices_(std::move(indices)) {
  if (indices_.empty()) throw std::invalid_argument("a selector needs at least one index");
  for (int i : indices_)
    if (i < 0 || i >= input_width)
      throw std::invalid_argument("index " + std::to_string(i) + " is outside [0, " +
                                  std::to_string(input_width) + ")");
  const int u = DeclareInputPort("u", input_width);
  DeclareOutputPort("y", static_cast<int>(indices_.size()), {u});
}

BlockDescriptor Selector::Describe() {
  BlockDescriptor d;
  d.type = "selector";
  d.summary = "Pick entries of a vector by 0-based index";
  d.equations = "y[j] = u[indices[j]]";
  d.width_rule = WidthRule::kFromInput;
  d.params = {
      {.name = "width",
       .type = ParamType::kInt,
       .constraint = Constraint::Range(1, kMaxPortWidth),
       .doc = "the width of the input u (else the width of the signal that drives it)"},
      {.name = "indices",
       .type = ParamType::kVector,
       .required = true,
       .constraint = Constraint::NonNegative(),
       .doc = "0-based indices into u, e.g. [2, 0]"},
  };
  d.inputs = {{.name = "u", .width = "width", .doc = "the vector to pick from"}};
  d.outputs = {{.name = "y", .width = "size of indices"}};
  return d;
}

std::unique_ptr<Block> Selector::Make(const BlockArgs& args) {
  std::vector<int> indices;
  for (double i : args.Vector("indices")) {
    if (i != std::floor(i))
      args.Fail("indices", ErrorKind::kBadValue, "every index must be an integer");
    if (i < 0 || i >= args.width()) {
      std::ostringstream index;  // i may be beyond any integer type
      index.precision(12);
      index << i;
      args.Fail("indices", ErrorKind::kOutOfRange,
                "index " + index.str() + " is out of range for an input of width " +
                    std::to_string(args.width()) + " (indices are 0-based)");
    }
    indices.push_back(static_cast<int>(i));
  }
  return std::make_unique<Selector>(args.id(), std::move(indices), args.width());
}

void Selector::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::SelectorOutput(static_cast<int>(indices_.size()), indices_.data(), c.input(0), y);
}

bool Selector::EmitOutput(BlockCode& code, int) const {
  // The indices are the block's structure: a table of the statement's own.
  code.UseKernel("blocks/kernels/selector.h");
  std::string table;
  for (size_t j = 0; j < indices_.size(); ++j) table += (j ? ", " : "") + BlockCode::Int(indices_[j]);
  code.Statement("{ static const int indices[] = {" + table + "}; blockflow::kernels::SelectorOutput(" +
                 BlockCode::Int(static_cast<long long>(indices_.size())) + ", indices, " + code.input(0) + ", " +
                 code.output(0) + "); }");
  return true;
}

}  // namespace blockflow
