#include "blockflow/blocks/math/min_max.h"

#include <string>
#include <vector>

#include "blockflow/blocks/kernels/min_max.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {
const ParamSpec kFunction{.name = "function",
                          .type = ParamType::kChoice,
                          .default_value = "min",
                          .choices = {"min", "max"},
                          .doc = "the smallest or the largest"};
const ParamSpec kInputs{.name = "inputs",
                        .type = ParamType::kInt,
                        .default_value = "1",
                        .constraint = Constraint::Range(1, 1024),
                        .doc = "the number of inputs; 1: over the elements of u0"};
}  // namespace

MinMax::MinMax(std::string name, Function function, int num_inputs, int width,
               bool locate_crossings)
    : Block(std::move(name), "min_max"), max_(function == Function::kMax),
      num_inputs_(num_inputs), width_(width) {
  CheckedParameter(kInputs, {static_cast<double>(num_inputs)});
  std::vector<int> inputs;
  for (int i = 0; i < num_inputs; ++i)
    inputs.push_back(DeclareInputPort("u" + std::to_string(i), width));
  num_outputs_ = num_inputs == 1 ? 1 : width;
  num_candidates_ = num_inputs == 1 ? width : num_inputs;
  DeclareOutputPort("y", num_outputs_, inputs);
  DeclareZeroCrossings(std::vector<int>(num_outputs_ * num_candidates_, -1), num_outputs_,
                       locate_crossings);
}

BlockDescriptor MinMax::Describe() {
  BlockDescriptor d;
  d.type = "min_max";
  d.summary = "The smallest or largest of the inputs per channel, or of one input's elements";
  d.equations =
      "inputs: 1: y = min_k u0[k] (or max); inputs: N: y[j] = min(u0[j], ..., u{N-1}[j]) (or "
      "max); ties to the first";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kFunction, kInputs, ZeroCrossingParam()};
  d.inputs = {{.name = "u0, u1, ...", .width = "width", .doc = "`inputs` inputs"}};
  d.outputs = {{.name = "y", .width = "width (1 when inputs: 1)"}};
  return d;
}

std::unique_ptr<Block> MinMax::Make(const BlockArgs& args) {
  const Function f = args.Choice(kFunction.name) == "max" ? Function::kMax : Function::kMin;
  return std::make_unique<MinMax>(args.id(), f, args.Int(kInputs.name), args.width(),
                                  ZeroCrossingLocated(args));
}

double MinMax::Candidate(const BlockContext& c, int j, int k) const {
  return num_inputs_ == 1 ? c.input(0)[k] : c.input(k)[j];
}

void MinMax::CalcOutput(const BlockContext& c, int, double* y) const {
  if (num_inputs_ == 1) {
    kernels::MinMaxOfElements(c.mode(), c.input(0), y);
    return;
  }
  for (int k = 0; k < num_inputs_; ++k) kernels::MinMaxPick(k, width_, c.mode(), c.input(k), y);
}

bool MinMax::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/min_max.h");
  if (num_inputs_ == 1) {
    code.Statement("blockflow::kernels::MinMaxOfElements(" + code.mode() + ", " + code.input(0) + ", " +
                   code.output(0) + ")");
    return true;
  }
  for (int k = 0; k < num_inputs_; ++k)
    code.Statement("blockflow::kernels::MinMaxPick(" + BlockCode::Int(k) + ", " + BlockCode::Int(width_) + ", " +
                   code.mode() + ", " + code.input(k) + ", " + code.output(0) + ")");
  return true;
}

void MinMax::CalcZeroCrossings(const BlockContext& c, double* g) const {
  const double* mode = c.mode();
  for (int j = 0; j < num_outputs_; ++j) {
    const double selected = Candidate(c, j, static_cast<int>(mode[j]));
    for (int k = 0; k < num_candidates_; ++k) {
      const double d = selected - Candidate(c, j, k);
      g[j * num_candidates_ + k] = max_ ? d : -d;
    }
  }
}

void MinMax::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  for (int j = 0; j < num_outputs_; ++j) {
    // At t = 0 every candidate competes; at a crossing those that
    // overtook the selected one (their function fell through zero), the
    // best of them winning: it has reached the selected one, and passes it.
    const int* row = crossed ? crossed + j * num_candidates_ : nullptr;
    int best = -1;
    for (int k = 0; k < num_candidates_; ++k) {
      if (row && row[k] >= 0) continue;
      if (best < 0 || Beats(Candidate(c, j, k), Candidate(c, j, best))) best = k;
    }
    if (best >= 0) mode[j] = best;
  }
}

}  // namespace blockflow
