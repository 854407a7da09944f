#include "blockflow/blocks/sources/ramp.h"

#include <algorithm>
#include <stdexcept>

#include "blockflow/blocks/kernels/ramp.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kSlope{.name = "slope",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .default_value = "1",
                       .doc = "rate of change, per second"};
const ParamSpec kStartTime{.name = "start_time",
                           .type = ParamType::kChannels,
                           .unit = "s",
                           .default_value = "0",
                           .doc = "when the ramp starts"};
const ParamSpec kInitialOutput{.name = "initial_output",
                               .type = ParamType::kChannels,
                               .unit = "any",
                               .default_value = "0",
                               .doc = "value before it"};
}  // namespace

Ramp::Ramp(std::string name, std::vector<double> slope, std::vector<double> start_time,
           std::vector<double> initial_output, SampleTime sample_time)
    : Block(std::move(name), "ramp") {
  width_ = static_cast<int>(std::max({slope.size(), start_time.size(), initial_output.size()}));
  slope_ = DeclareParameter(kSlope, std::move(slope), width_);
  start_time_ = DeclareParameter(kStartTime, std::move(start_time), width_);
  initial_output_ = DeclareParameter(kInitialOutput, std::move(initial_output), width_);
  DeclareOutputPort("y", width_, /* feedthrough = */ {});
  DeclareSampleTime(sample_time);
  DeclareTimeVarying();
}

BlockDescriptor Ramp::Describe() {
  BlockDescriptor d;
  d.type = "ramp";
  d.summary = "A ramp per channel that starts at start_time";
  d.equations =
      "y = initial_output + slope (t - start_time) for t >= start_time, else initial_output";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kSlope,
      kStartTime,
      kInitialOutput,
      SampleTimeParam("continuous"),
  };
  d.outputs = {{.name = "y", .width = "width", .doc = "the ramp"}};
  return d;
}

std::unique_ptr<Block> Ramp::Make(const BlockArgs& args) {
  return std::make_unique<Ramp>(args.id(), args.Channels(kSlope.name),
                                args.Channels(kStartTime.name), args.Channels(kInitialOutput.name),
                                args.sample_time());
}

void Ramp::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::RampOutput(width_, c.time(), c.parameter(slope_), c.parameter(start_time_),
                      c.parameter(initial_output_), y);
}

bool Ramp::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/ramp.h");
  code.Statement("blockflow::kernels::RampOutput(" + BlockCode::Int(width_) + ", " + BlockCode::time() + ", " +
                 code.parameter(slope_) + ", " + code.parameter(start_time_) + ", " +
                 code.parameter(initial_output_) + ", " + code.output(0) + ")");
  return true;
}

}  // namespace blockflow
