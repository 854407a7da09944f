#include "blockflow/blocks/nonlinear/relay.h"

#include "blockflow/blocks/kernels/relay.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {
ParamSpec Channels(std::string name, std::string default_value, std::string doc) {
  return {.name = std::move(name),
          .type = ParamType::kChannels,
          .unit = "any",
          .default_value = std::move(default_value),
          .doc = std::move(doc)};
}
const ParamSpec kOnPoint = Channels("on_point", "0.5", "switch on when u >= on_point");
const ParamSpec kOffPoint = Channels("off_point", "-0.5", "switch off when u <= off_point (<= on_point)");
const ParamSpec kOnValue = Channels("on_value", "1", "y when on");
const ParamSpec kOffValue = Channels("off_value", "0", "y when off");
}  // namespace

Relay::Relay(std::string name, Points p, int width, bool locate_crossings)
    : Block(std::move(name), "relay"), width_(width) {
  on_point_ = DeclareParameter(kOnPoint, std::move(p.on_point), width);
  off_point_ = DeclareParameter(kOffPoint, std::move(p.off_point), width);
  on_value_ = DeclareParameter(kOnValue, std::move(p.on_value), width);
  off_value_ = DeclareParameter(kOffValue, std::move(p.off_value), width);
  for (int i = 0; i < width; ++i)
    if (!(parameter(off_point_).value[i] <= parameter(on_point_).value[i]))
      FailParameter(kOffPoint, ErrorKind::kOutOfRange, "is above on_point in channel " + std::to_string(i));
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
  std::vector<int> directions;
  for (int i = 0; i < width; ++i) directions.insert(directions.end(), {1, -1});
  DeclareZeroCrossings(std::move(directions), width, locate_crossings);
}

BlockDescriptor Relay::Describe() {
  BlockDescriptor d;
  d.type = "relay";
  d.summary = "On/off switch with hysteresis";
  d.equations = "on when u >= on_point, off when u <= off_point; y = on_value or off_value";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kOnPoint, kOffPoint, kOnValue, kOffValue, ZeroCrossingParam()};
  d.inputs = {{.name = "u", .width = "width"}};
  d.outputs = {{.name = "y", .width = "width"}};
  return d;
}

std::unique_ptr<Block> Relay::Make(const BlockArgs& args) {
  Points p{args.Channels(kOnPoint.name), args.Channels(kOffPoint.name), args.Channels(kOnValue.name),
           args.Channels(kOffValue.name)};
  return std::make_unique<Relay>(args.id(), std::move(p), args.width(), ZeroCrossingLocated(args));
}

void Relay::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::RelayOutput(width_, c.parameter(on_value_), c.parameter(off_value_), c.mode(), y);
}

bool Relay::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/relay.h");
  code.Statement("blockflow::kernels::RelayOutput(" + BlockCode::Int(width_) + ", " + code.parameter(on_value_) +
                 ", " + code.parameter(off_value_) + ", " + code.mode() + ", " + code.output(0) + ")");
  return true;
}

void Relay::CalcZeroCrossings(const BlockContext& c, double* g) const {
  const double* u = c.input(0);
  const double* on = c.parameter(on_point_);
  const double* off = c.parameter(off_point_);
  for (int i = 0; i < width_; ++i) {
    g[2 * i] = u[i] - on[i];
    g[2 * i + 1] = u[i] - off[i];
  }
}

void Relay::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  const double* u = c.input(0);
  const double* on = c.parameter(on_point_);
  for (int i = 0; i < width_; ++i) {
    if (!crossed) mode[i] = u[i] >= on[i] ? 1.0 : 0.0;
    else if (crossed[2 * i] > 0) mode[i] = 1.0;
    else if (crossed[2 * i + 1] < 0) mode[i] = 0.0;
  }
}

}  // namespace blockflow
