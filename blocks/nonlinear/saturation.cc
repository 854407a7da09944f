#include "blockflow/blocks/nonlinear/saturation.h"

#include <algorithm>
#include <stdexcept>

#include "blockflow/blocks/kernels/saturation.h"
#include "blockflow/blocks/nonlinear/dead_zone.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kLower{.name = "lower",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .default_value = "-1",
                       .doc = "lower limit"};
const ParamSpec kUpper{.name = "upper",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .default_value = "1",
                       .doc = "upper limit (>= lower)"};
}  // namespace

Saturation::Saturation(std::string name, std::vector<double> lower, std::vector<double> upper,
                       int width, bool locate_crossings)
    : Block(std::move(name), "saturation"), width_(width) {
  lower_ = DeclareParameter(kLower, std::move(lower), width);
  upper_ = DeclareParameter(kUpper, std::move(upper), width);
  for (int i = 0; i < width; ++i)
    if (!(parameter(lower_).value[i] <= parameter(upper_).value[i]))
      FailParameter(kLower, ErrorKind::kOutOfRange,
                    "is above upper in channel " + std::to_string(i));
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
  DeclareZeroCrossings(std::vector<int>(2 * width, 0), width, locate_crossings);
}

BlockDescriptor Saturation::Describe() {
  BlockDescriptor d;
  d.type = "saturation";
  d.summary = "Limit a signal to [lower, upper]";
  d.equations = "y = clamp(u, lower, upper)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {
      kLower,
      kUpper,
      ZeroCrossingParam(),
  };
  d.inputs = {{.name = "u", .width = "width"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "the limited signal"}};
  return d;
}

std::unique_ptr<Block> Saturation::Make(const BlockArgs& args) {
  return std::make_unique<Saturation>(args.id(), args.Channels(kLower.name),
                                      args.Channels(kUpper.name), args.width(), ZeroCrossingLocated(args));
}

void Saturation::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::SaturationOutput(width_, c.parameter(lower_), c.parameter(upper_), c.mode(), c.input(0), y);
}

bool Saturation::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/saturation.h");
  code.Statement("blockflow::kernels::SaturationOutput(" + BlockCode::Int(width_) + ", " + code.parameter(lower_) +
                 ", " + code.parameter(upper_) + ", " + code.mode() + ", " + code.input(0) + ", " + code.output(0) +
                 ")");
  return true;
}

void Saturation::CalcZeroCrossings(const BlockContext& c, double* g) const {
  const double* u = c.input(0);
  const double* lower = c.parameter(lower_);
  const double* upper = c.parameter(upper_);
  for (int i = 0; i < width_; ++i) {
    g[2 * i] = u[i] - lower[i];
    g[2 * i + 1] = u[i] - upper[i];
  }
}

void Saturation::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  const double* u = c.input(0);
  const double* lower = c.parameter(lower_);
  const double* upper = c.parameter(upper_);
  for (int i = 0; i < width_; ++i) {
    if (!crossed) {
      mode[i] = u[i] > upper[i] ? 1.0 : u[i] < lower[i] ? -1.0 : 0.0;
      continue;
    }
    mode[i] = BandMode(mode[i], crossed[2 * i], crossed[2 * i + 1]);
  }
}

}  // namespace blockflow
