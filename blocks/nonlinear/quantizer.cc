#include "blockflow/blocks/nonlinear/quantizer.h"

#include <algorithm>
#include <cmath>

#include "blockflow/blocks/kernels/quantizer.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {
const ParamSpec kInterval{.name = "interval",
                          .type = ParamType::kChannels,
                          .unit = "any",
                          .default_value = "0.5",
                          .constraint = Constraint::Positive(),
                          .doc = "quantization interval q (> 0)"};
}  // namespace

double LevelAfterCrossing(double level, double nearest, int up_crossed, int down_crossed) {
  if (up_crossed > 0) return std::max(nearest, level + 1.0);
  if (down_crossed < 0) return std::min(nearest, level - 1.0);
  return level;
}

Quantizer::Quantizer(std::string name, std::vector<double> interval, int width, bool locate_crossings)
    : Block(std::move(name), "quantizer"), width_(width) {
  interval_ = DeclareParameter(kInterval, std::move(interval), width);
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
  std::vector<int> directions;
  for (int i = 0; i < width; ++i) directions.insert(directions.end(), {1, -1});
  DeclareZeroCrossings(std::move(directions), width, locate_crossings);
}

BlockDescriptor Quantizer::Describe() {
  BlockDescriptor d;
  d.type = "quantizer";
  d.summary = "Round a signal to a multiple of an interval";
  d.equations = "y = interval * round(u / interval)  (half away from zero)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kInterval, ZeroCrossingParam()};
  d.inputs = {{.name = "u", .width = "width"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "the quantized signal"}};
  return d;
}

std::unique_ptr<Block> Quantizer::Make(const BlockArgs& args) {
  return std::make_unique<Quantizer>(args.id(), args.Channels(kInterval.name), args.width(),
                                     ZeroCrossingLocated(args));
}

void Quantizer::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::QuantizerOutput(width_, c.parameter(interval_), c.mode(), y);
}

bool Quantizer::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/quantizer.h");
  code.Statement("blockflow::kernels::QuantizerOutput(" + BlockCode::Int(width_) + ", " + code.parameter(interval_) +
                 ", " + code.mode() + ", " + code.output(0) + ")");
  return true;
}

void Quantizer::CalcZeroCrossings(const BlockContext& c, double* g) const {
  const double* u = c.input(0);
  const double* q = c.parameter(interval_);
  const double* level = c.mode();
  for (int i = 0; i < width_; ++i) {
    g[2 * i] = u[i] - q[i] * (level[i] + 0.5);
    g[2 * i + 1] = u[i] - q[i] * (level[i] - 0.5);
  }
}

void Quantizer::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  const double* u = c.input(0);
  const double* q = c.parameter(interval_);
  for (int i = 0; i < width_; ++i) {
    const double nearest = std::round(u[i] / q[i]);
    mode[i] = crossed ? LevelAfterCrossing(mode[i], nearest, crossed[2 * i], crossed[2 * i + 1]) : nearest;
  }
}

}  // namespace blockflow
