#include "blockflow/blocks/nonlinear/multiport_switch.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "blockflow/blocks/kernels/multiport_switch.h"
#include "blockflow/blocks/nonlinear/quantizer.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {
const ParamSpec kInputs{.name = "inputs",
                        .type = ParamType::kInt,
                        .default_value = "3",
                        .constraint = Constraint::Range(1, 1024),
                        .doc = "the number N of data inputs u0 ... u{N-1}"};
const ParamSpec kIndexing{.name = "indexing",
                          .type = ParamType::kChoice,
                          .default_value = "one_based",
                          .choices = {"one_based", "zero_based"},
                          .doc = "one_based: control 1 selects u0; zero_based: control 0 selects u0"};
const ParamSpec kOutOfRange{.name = "out_of_range",
                            .type = ParamType::kChoice,
                            .default_value = "error",
                            .choices = {"error", "clip"},
                            .doc = "a control that selects no input stops the run (error) or "
                                   "selects the nearest end, u0 or u{N-1} (clip)"};

// The control values where trunc(control) leaves level n, above and below
// (trunc toward zero: level 0 spans (-1, 1)).
double UpperEdge(double n) { return n >= 0.0 ? n + 1.0 : n; }
double LowerEdge(double n) { return n > 0.0 ? n : n - 1.0; }
}  // namespace

MultiportSwitch::MultiportSwitch(std::string name, int num_inputs, Indexing indexing,
                                 OutOfRange out_of_range, int width, bool locate_crossings)
    : Block(std::move(name), "multiport_switch"), num_inputs_(num_inputs),
      base_(indexing == Indexing::kOneBased ? 1 : 0), out_of_range_(out_of_range), width_(width) {
  static_cast<void>(CheckedParameter(kInputs, {static_cast<double>(num_inputs)}));
  std::vector<int> inputs{DeclareInputPort("control", 1)};
  for (int k = 0; k < num_inputs; ++k) inputs.push_back(DeclareInputPort("u" + std::to_string(k), width));
  DeclareOutputPort("y", width, inputs);
  DeclareZeroCrossings({1, -1}, 1, locate_crossings);
}

BlockDescriptor MultiportSwitch::Describe() {
  BlockDescriptor d;
  d.type = "multiport_switch";
  d.summary = "Pass the data input that a control selects";
  d.equations =
      "y = u{k}, k = trunc(control) - 1 (one_based) or trunc(control) (zero_based); "
      "k outside [0, inputs - 1]: error, or clip to it";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kInputs, kIndexing, kOutOfRange, ZeroCrossingParam()};
  d.inputs = {{.name = "control", .width = "1", .doc = "the index (truncated toward zero)"},
              {.name = "u0, u1, ...",
               .width = "width",
               .doc = "one data input per `inputs`; `width` is the first connection's, so give it "
                      "when the control is wired first"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "the selected input"}};
  return d;
}

std::unique_ptr<Block> MultiportSwitch::Make(const BlockArgs& args) {
  const Indexing indexing =
      args.Choice(kIndexing.name) == "zero_based" ? Indexing::kZeroBased : Indexing::kOneBased;
  const OutOfRange out_of_range =
      args.Choice(kOutOfRange.name) == "clip" ? OutOfRange::kClip : OutOfRange::kError;
  return std::make_unique<MultiportSwitch>(args.id(), args.Int(kInputs.name), indexing, out_of_range,
                                           args.width(), ZeroCrossingLocated(args));
}

void MultiportSwitch::CalcOutput(const BlockContext& c, int, double* y) const {
  // Clipped here; UpdateModes refuses a level out of range when asked to
  // (before the modes are set at t = 0, the level is 0).
  const int k = kernels::MultiportSwitchIndex(c.mode()[0], base_, num_inputs_);
  kernels::MultiportSwitchPick(k, base_, num_inputs_, width_, c.mode(), c.input(1 + k), y);
}

bool MultiportSwitch::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/multiport_switch.h");
  for (int k = 0; k < num_inputs_; ++k)
    code.Statement("blockflow::kernels::MultiportSwitchPick(" + BlockCode::Int(k) + ", " + BlockCode::Int(base_) +
                   ", " + BlockCode::Int(num_inputs_) + ", " + BlockCode::Int(width_) + ", " + code.mode() + ", " +
                   code.input(1 + k) + ", " + code.output(0) + ")");
  return true;
}

void MultiportSwitch::CalcZeroCrossings(const BlockContext& c, double* g) const {
  const double control = c.input(0)[0];
  const double n = c.mode()[0];
  g[0] = control - UpperEdge(n);
  g[1] = control - LowerEdge(n);
}

void MultiportSwitch::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  // Far beyond any index (a control of 1e300) the level stays a finite
  // number that selects no input.
  const double control = c.input(0)[0];
  const double truncated = std::clamp(std::trunc(control), -1e9, 1e9);
  mode[0] = crossed ? LevelAfterCrossing(mode[0], truncated, crossed[0], crossed[1]) : truncated;
  const double k = mode[0] - base_;
  if (out_of_range_ == OutOfRange::kError && (k < 0.0 || k > num_inputs_ - 1)) {
    std::ostringstream message;
    message << "control " << control << " selects no data input (indices " << base_ << " to "
            << base_ + num_inputs_ - 1 << "; out_of_range: clip picks the nearest)";
    throw std::out_of_range(message.str());
  }
}

}  // namespace blockflow
