#include "blockflow/blocks/nonlinear/hit_crossing.h"

#include <limits>

#include "blockflow/blocks/kernels/hit_crossing.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {
const ParamSpec kOffset{.name = "offset",
                        .type = ParamType::kChannels,
                        .unit = "any",
                        .default_value = "0",
                        .doc = "the value whose crossing is detected"};
const ParamSpec kDirection{.name = "direction",
                           .type = ParamType::kChoice,
                           .default_value = "either",
                           .choices = {"rising", "falling", "either"},
                           .doc = "which crossings count"};
}  // namespace

HitCrossing::HitCrossing(std::string name, std::vector<double> offset, int direction, int width,
                         bool locate_crossings)
    : Block(std::move(name), "hit_crossing"), width_(width) {
  offset_ = DeclareParameter(kOffset, std::move(offset), width);
  const int u = DeclareInputPort("u", width);
  (void)u;
  // y reads the modes and the time only: no direct feedthrough.
  DeclareOutputPort("y", width, {});
  DeclareOutputPort("count", width, {});
  DeclareZeroCrossings(std::vector<int>(width, direction), 2 * width, locate_crossings);
}

BlockDescriptor HitCrossing::Describe() {
  BlockDescriptor d;
  d.type = "hit_crossing";
  d.summary = "Detect a signal crossing an offset, located exactly in time";
  d.equations = "y = 1 at a crossing of u through offset, else 0; count = crossings so far";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kOffset, kDirection, ZeroCrossingParam()};
  d.inputs = {{.name = "u", .width = "width"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "1 at the instant of a crossing"},
               {.name = "count", .width = "width", .doc = "crossings so far"}};
  return d;
}

std::unique_ptr<Block> HitCrossing::Make(const BlockArgs& args) {
  const std::string d = args.Choice(kDirection.name);
  const int direction = d == "rising" ? 1 : d == "falling" ? -1 : 0;
  return std::make_unique<HitCrossing>(args.id(), args.Channels(kOffset.name), direction, args.width(),
                                       ZeroCrossingLocated(args));
}

void HitCrossing::CalcOutput(const BlockContext& c, int port, double* y) const {
  kernels::HitCrossingOutput(port == 1, width_, c.mode(), c.time(), y);
}

bool HitCrossing::EmitOutput(BlockCode& code, int port) const {
  code.UseKernel("blocks/kernels/hit_crossing.h");
  code.Statement("blockflow::kernels::HitCrossingOutput(" + BlockCode::Bool(port == 1) + ", " +
                 BlockCode::Int(width_) + ", " + code.mode() + ", " + BlockCode::time() + ", " + code.output(port) +
                 ")");
  return true;
}

void HitCrossing::CalcZeroCrossings(const BlockContext& c, double* g) const {
  const double* u = c.input(0);
  const double* offset = c.parameter(offset_);
  for (int i = 0; i < width_; ++i) g[i] = u[i] - offset[i];
}

void HitCrossing::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  for (int i = 0; i < width_; ++i) {
    if (!crossed) {
      mode[2 * i] = 0.0;
      mode[2 * i + 1] = -std::numeric_limits<double>::infinity();
    } else if (crossed[i] != 0) {
      mode[2 * i] += 1.0;
      mode[2 * i + 1] = c.time();
    }
  }
}

}  // namespace blockflow
