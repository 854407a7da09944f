#include "blockflow/blocks/nonlinear/dead_zone.h"

#include "blockflow/blocks/kernels/dead_zone.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {
const ParamSpec kStart{.name = "start",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .default_value = "-0.5",
                       .doc = "lower end of the dead zone"};
const ParamSpec kEnd{.name = "end",
                     .type = ParamType::kChannels,
                     .unit = "any",
                     .default_value = "0.5",
                     .doc = "upper end of the dead zone (>= start)"};
}  // namespace

double BandMode(double mode, int low_crossed, int high_crossed) {
  if (high_crossed > 0) return 1.0;
  if (low_crossed < 0) return -1.0;
  if (high_crossed < 0 || low_crossed > 0) return 0.0;
  return mode;
}

DeadZone::DeadZone(std::string name, std::vector<double> start, std::vector<double> end, int width,
                   bool locate_crossings)
    : Block(std::move(name), "dead_zone"), width_(width) {
  start_ = DeclareParameter(kStart, std::move(start), width);
  end_ = DeclareParameter(kEnd, std::move(end), width);
  for (int i = 0; i < width; ++i)
    if (!(parameter(start_).value[i] <= parameter(end_).value[i]))
      FailParameter(kStart, ErrorKind::kOutOfRange, "is above end in channel " + std::to_string(i));
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
  DeclareZeroCrossings(std::vector<int>(2 * width, 0), width, locate_crossings);
}

BlockDescriptor DeadZone::Describe() {
  BlockDescriptor d;
  d.type = "dead_zone";
  d.summary = "Zero output inside [start, end], the excess outside";
  d.equations = "y = u - start (u < start), 0 (start <= u <= end), u - end (u > end)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kStart, kEnd, ZeroCrossingParam()};
  d.inputs = {{.name = "u", .width = "width"}};
  d.outputs = {{.name = "y", .width = "width"}};
  return d;
}

std::unique_ptr<Block> DeadZone::Make(const BlockArgs& args) {
  return std::make_unique<DeadZone>(args.id(), args.Channels(kStart.name), args.Channels(kEnd.name),
                                    args.width(), ZeroCrossingLocated(args));
}

void DeadZone::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::DeadZoneOutput(width_, c.parameter(start_), c.parameter(end_), c.mode(), c.input(0), y);
}

bool DeadZone::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/dead_zone.h");
  code.Statement("blockflow::kernels::DeadZoneOutput(" + BlockCode::Int(width_) + ", " + code.parameter(start_) +
                 ", " + code.parameter(end_) + ", " + code.mode() + ", " + code.input(0) + ", " + code.output(0) +
                 ")");
  return true;
}

void DeadZone::CalcZeroCrossings(const BlockContext& c, double* g) const {
  const double* u = c.input(0);
  const double* start = c.parameter(start_);
  const double* end = c.parameter(end_);
  for (int i = 0; i < width_; ++i) {
    g[2 * i] = u[i] - start[i];
    g[2 * i + 1] = u[i] - end[i];
  }
}

void DeadZone::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  const double* u = c.input(0);
  const double* start = c.parameter(start_);
  const double* end = c.parameter(end_);
  for (int i = 0; i < width_; ++i)
    mode[i] = crossed ? BandMode(mode[i], crossed[2 * i], crossed[2 * i + 1])
                      : u[i] > end[i] ? 1.0 : u[i] < start[i] ? -1.0 : 0.0;
}

}  // namespace blockflow
