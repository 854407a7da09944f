#include "blockflow/blocks/sources/chirp.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "blockflow/blocks/kernels/chirp.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kAmplitude{.name = "amplitude",
                           .type = ParamType::kChannels,
                           .unit = "any",
                           .default_value = "1",
                           .doc = "peak value"};
const ParamSpec kInitialFrequency{.name = "initial_frequency",
                                  .type = ParamType::kChannels,
                                  .unit = "Hz",
                                  .default_value = "0.1",
                                  .constraint = Constraint::NonNegative(),
                                  .doc = "f0, the frequency at t = 0"};
const ParamSpec kTargetTime{.name = "target_time",
                            .type = ParamType::kChannels,
                            .unit = "s",
                            .default_value = "100",
                            .constraint = Constraint::Positive(),
                            .doc = "T, when the frequency reaches f1 (the sweep goes on after it)"};
const ParamSpec kTargetFrequency{.name = "target_frequency",
                                 .type = ParamType::kChannels,
                                 .unit = "Hz",
                                 .default_value = "1",
                                 .constraint = Constraint::NonNegative(),
                                 .doc = "f1, the frequency at t = T"};

}  // namespace

Chirp::Chirp(std::string name, Sweep s, SampleTime sample_time) : Block(std::move(name), "chirp") {
  width_ = static_cast<int>(std::max({s.amplitude.size(), s.initial_frequency.size(), s.target_time.size(),
                                      s.target_frequency.size()}));
  amplitude_ = DeclareParameter(kAmplitude, std::move(s.amplitude), width_);
  initial_frequency_ = DeclareParameter(kInitialFrequency, std::move(s.initial_frequency), width_);
  target_time_ = DeclareParameter(kTargetTime, std::move(s.target_time), width_);
  target_frequency_ = DeclareParameter(kTargetFrequency, std::move(s.target_frequency), width_);
  DeclareOutputPort("y", width_, /* feedthrough = */ {});
  DeclareOutputPort("ydot", width_, /* feedthrough = */ {});
  DeclareOutputPort("yddot", width_, /* feedthrough = */ {});
  DeclareSampleTime(sample_time);
  DeclareTimeVarying();
}

BlockDescriptor Chirp::Describe() {
  BlockDescriptor d;
  d.type = "chirp";
  d.summary = "Linear swept-frequency sine from f0 at t = 0 to f1 at T (and on), with its exact derivatives";
  d.equations =
      "y = A sin(phi),  phi = 2 pi (f0 + (f1 - f0) t / (2 T)) t;  ydot = A phi' cos(phi),\n"
      "yddot = A (phi'' cos(phi) - phi'^2 sin(phi)),  phi' = 2 pi (f0 + (f1 - f0) t / T),  "
      "phi'' = 2 pi (f1 - f0) / T";
  d.width_rule = WidthRule::kChannels;
  d.params = {kAmplitude, kInitialFrequency, kTargetTime, kTargetFrequency, SampleTimeParam("continuous")};
  d.outputs = {{.name = "y", .width = "width", .doc = "the chirp"},
               {.name = "ydot", .width = "width", .doc = "its derivative"},
               {.name = "yddot", .width = "width", .doc = "its second derivative"}};
  return d;
}

std::unique_ptr<Block> Chirp::Make(const BlockArgs& args) {
  Sweep s{args.Channels(kAmplitude.name), args.Channels(kInitialFrequency.name), args.Channels(kTargetTime.name),
          args.Channels(kTargetFrequency.name)};
  return std::make_unique<Chirp>(args.id(), std::move(s), args.sample_time());
}

void Chirp::CalcOutput(const BlockContext& c, int port, double* y) const {
  kernels::ChirpOutput(port, width_, c.time(), c.parameter(amplitude_), c.parameter(initial_frequency_),
                       c.parameter(target_time_), c.parameter(target_frequency_), y);
}

bool Chirp::EmitOutput(BlockCode& code, int port) const {
  code.UseKernel("blocks/kernels/chirp.h");
  code.Statement("blockflow::kernels::ChirpOutput(" + BlockCode::Int(port) + ", " + BlockCode::Int(width_) + ", " +
                 BlockCode::time() + ", " + code.parameter(amplitude_) + ", " + code.parameter(initial_frequency_) +
                 ", " + code.parameter(target_time_) + ", " + code.parameter(target_frequency_) + ", " +
                 code.output(port) + ")");
  return true;
}

}  // namespace blockflow
