#include "blockflow/blocks/sources/sine.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "blockflow/blocks/kernels/sine.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kAmplitude{.name = "amplitude",
                           .type = ParamType::kChannels,
                           .unit = "any",
                           .default_value = "1",
                           .doc = "peak deviation from bias"};
const ParamSpec kFrequency{.name = "frequency",
                           .type = ParamType::kChannels,
                           .unit = "Hz",
                           .default_value = "1",
                           .doc = "frequency in Hz"};
const ParamSpec kPhase{.name = "phase",
                       .type = ParamType::kChannels,
                       .unit = "rad",
                       .default_value = "0",
                       .doc = "phase at t = 0"};
const ParamSpec kBias{.name = "bias",
                      .type = ParamType::kChannels,
                      .unit = "any",
                      .default_value = "0",
                      .doc = "offset"};
}  // namespace

Sine::Sine(std::string name, std::vector<double> amplitude, std::vector<double> frequency,
           std::vector<double> phase, std::vector<double> bias, SampleTime sample_time)
    : Block(std::move(name), "sine") {
  width_ = static_cast<int>(
      std::max({amplitude.size(), frequency.size(), phase.size(), bias.size()}));
  amplitude_ = DeclareParameter(kAmplitude, std::move(amplitude), width_);
  frequency_ = DeclareParameter(kFrequency, std::move(frequency), width_);
  phase_ = DeclareParameter(kPhase, std::move(phase), width_);
  bias_ = DeclareParameter(kBias, std::move(bias), width_);
  DeclareOutputPort("y", width_, /* feedthrough = */ {});
  DeclareOutputPort("ydot", width_, /* feedthrough = */ {});
  DeclareOutputPort("yddot", width_, /* feedthrough = */ {});
  DeclareSampleTime(sample_time);
  DeclareTimeVarying();
}

BlockDescriptor Sine::Describe() {
  BlockDescriptor d;
  d.type = "sine";
  d.summary = "A sine wave per channel, with its exact derivatives";
  d.equations =
      "y = bias + amplitude sin(w t + phase),  ydot = amplitude w cos(w t + phase),\n"
      "yddot = -amplitude w^2 sin(w t + phase),  w = 2 pi frequency";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kAmplitude,
      kFrequency,
      kPhase,
      kBias,
      SampleTimeParam("continuous"),
  };
  d.outputs = {{.name = "y", .width = "width", .doc = "the wave"},
               {.name = "ydot", .width = "width", .doc = "its derivative"},
               {.name = "yddot", .width = "width", .doc = "its second derivative"}};
  return d;
}

std::unique_ptr<Block> Sine::Make(const BlockArgs& args) {
  return std::make_unique<Sine>(args.id(), args.Channels(kAmplitude.name),
                                args.Channels(kFrequency.name), args.Channels(kPhase.name),
                                args.Channels(kBias.name), args.sample_time());
}

void Sine::CalcOutput(const BlockContext& c, int port, double* y) const {
  kernels::SineOutput(port, width_, c.time(), c.parameter(amplitude_), c.parameter(frequency_),
                      c.parameter(phase_), c.parameter(bias_), y);
}

bool Sine::EmitOutput(BlockCode& code, int port) const {
  code.UseKernel("blocks/kernels/sine.h");
  code.Statement("blockflow::kernels::SineOutput(" + BlockCode::Int(port) + ", " + BlockCode::Int(width_) + ", " +
                 BlockCode::time() + ", " + code.parameter(amplitude_) + ", " + code.parameter(frequency_) + ", " +
                 code.parameter(phase_) + ", " + code.parameter(bias_) + ", " + code.output(port) + ")");
  return true;
}

}  // namespace blockflow
