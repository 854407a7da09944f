#include "blockflow/blocks/nonlinear/switch.h"

#include "blockflow/blocks/kernels/switch.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {
const ParamSpec kCriterion{.name = "criterion",
                           .type = ParamType::kChoice,
                           .default_value = "ge",
                           .choices = {"ge", "gt", "ne"},
                           .doc = "pass u1 when ge: u2 >= threshold, gt: u2 > threshold, ne: u2 != 0"};
const ParamSpec kThreshold{.name = "threshold",
                           .type = ParamType::kChannels,
                           .unit = "any",
                           .default_value = "0",
                           .doc = "the threshold (ge, gt)"};
}  // namespace

Switch::Switch(std::string name, Criterion criterion, std::vector<double> threshold, int width,
               bool locate_crossings)
    : Block(std::move(name), "switch"), criterion_(criterion), width_(width) {
  threshold_ = DeclareParameter(kThreshold, std::move(threshold), width);
  const int u1 = DeclareInputPort("u1", width);
  const int u2 = DeclareInputPort("u2", width);
  const int u3 = DeclareInputPort("u3", width);
  DeclareOutputPort("y", width, {u1, u2, u3});
  DeclareZeroCrossings(std::vector<int>(width, 0), width, locate_crossings);
}

BlockDescriptor Switch::Describe() {
  BlockDescriptor d;
  d.type = "switch";
  d.summary = "Pass u1 or u3, by a criterion on u2";
  d.equations = "y = u1 if criterion(u2) else u3";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kCriterion, kThreshold, ZeroCrossingParam()};
  d.inputs = {{.name = "u1", .width = "width", .doc = "passed when the criterion holds"},
              {.name = "u2", .width = "width", .doc = "the control"},
              {.name = "u3", .width = "width", .doc = "passed otherwise"}};
  d.outputs = {{.name = "y", .width = "width"}};
  return d;
}

std::unique_ptr<Block> Switch::Make(const BlockArgs& args) {
  const std::string c = args.Choice(kCriterion.name);
  const Criterion criterion = c == "gt" ? Criterion::kGt : c == "ne" ? Criterion::kNe : Criterion::kGe;
  return std::make_unique<Switch>(args.id(), criterion, args.Channels(kThreshold.name), args.width(),
                                  ZeroCrossingLocated(args));
}

bool Switch::Holds(double u2, double threshold) const {
  switch (criterion_) {
    case Criterion::kGe: return u2 >= threshold;
    case Criterion::kGt: return u2 > threshold;
    case Criterion::kNe: return u2 != 0.0;
  }
  return false;
}

void Switch::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::SwitchOutput(width_, c.mode(), c.input(0), c.input(2), y);
}

bool Switch::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/switch.h");
  code.Statement("blockflow::kernels::SwitchOutput(" + BlockCode::Int(width_) + ", " + code.mode() + ", " +
                 code.input(0) + ", " + code.input(2) + ", " + code.output(0) + ")");
  return true;
}

void Switch::CalcZeroCrossings(const BlockContext& c, double* g) const {
  const double* u2 = c.input(1);
  const double* threshold = c.parameter(threshold_);
  for (int i = 0; i < width_; ++i) g[i] = criterion_ == Criterion::kNe ? u2[i] : u2[i] - threshold[i];
}

void Switch::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  const double* u2 = c.input(1);
  const double* threshold = c.parameter(threshold_);
  for (int i = 0; i < width_; ++i) {
    if (!crossed) mode[i] = Holds(u2[i], threshold[i]) ? 1.0 : 0.0;
    // Through zero, u2 != 0 holds on either side; ge and gt hold above.
    else if (crossed[i] != 0) mode[i] = (criterion_ == Criterion::kNe || crossed[i] > 0) ? 1.0 : 0.0;
  }
}

}  // namespace blockflow
