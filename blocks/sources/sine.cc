#include "blockflow/blocks/sources/sine.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace blockflow {

namespace {
// `v` broadcast to `width` values; throws unless it has 1 or `width`.
std::vector<double> PerChannel(std::vector<double> v, size_t width, const char* name) {
  if (v.size() == 1) v.assign(width, v[0]);
  if (v.size() != width)
    throw std::invalid_argument(std::string(name) + " must have 1 or " +
                                std::to_string(width) + " values");
  return v;
}
}  // namespace

Sine::Sine(std::string name, std::vector<double> amplitude, std::vector<double> frequency,
           std::vector<double> phase, std::vector<double> bias, SampleTime sample_time)
    : Block(std::move(name), "sine") {
  const size_t n = std::max({amplitude.size(), frequency.size(), phase.size(), bias.size()});
  width_ = static_cast<int>(n);
  amplitude_ = DeclareParameter("amplitude", PerChannel(std::move(amplitude), n, "amplitude"));
  frequency_ = DeclareParameter("frequency", PerChannel(std::move(frequency), n, "frequency"));
  phase_ = DeclareParameter("phase", PerChannel(std::move(phase), n, "phase"));
  bias_ = DeclareParameter("bias", PerChannel(std::move(bias), n, "bias"));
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
      {"amplitude", ParamType::kChannels, "any", "1", false, {}, {}, "peak deviation from bias"},
      {"frequency", ParamType::kChannels, "Hz", "1", false, {}, {}, "frequency in Hz"},
      {"phase", ParamType::kChannels, "rad", "0", false, {}, {}, "phase at t = 0"},
      {"bias", ParamType::kChannels, "any", "0", false, {}, {}, "offset"},
      SampleTimeParam("continuous"),
  };
  d.outputs = {{"y", "width", false, "the wave"},
               {"ydot", "width", false, "its derivative"},
               {"yddot", "width", false, "its second derivative"}};
  return d;
}

std::unique_ptr<Block> Sine::Make(const BlockArgs& args) {
  return std::make_unique<Sine>(args.id(), args.Channels("amplitude"), args.Channels("frequency"),
                                args.Channels("phase"), args.Channels("bias"),
                                args.sample_time());
}

void Sine::CalcOutput(const BlockContext& c, int port, double* y) const {
  const double t = c.time();
  const double* amplitude = c.parameter(amplitude_);
  const double* frequency = c.parameter(frequency_);
  const double* phase = c.parameter(phase_);
  const double* bias = c.parameter(bias_);
  for (int i = 0; i < width_; ++i) {
    const double w = 2.0 * std::numbers::pi * frequency[i];
    const double angle = w * t + phase[i];
    switch (port) {
      case 0: y[i] = bias[i] + amplitude[i] * std::sin(angle); break;
      case 1: y[i] = amplitude[i] * w * std::cos(angle); break;
      default: y[i] = -amplitude[i] * w * w * std::sin(angle); break;
    }
  }
}

}  // namespace blockflow
