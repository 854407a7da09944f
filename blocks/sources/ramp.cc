#include "blockflow/blocks/sources/ramp.h"

#include <algorithm>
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

Ramp::Ramp(std::string name, std::vector<double> slope, std::vector<double> start_time,
           std::vector<double> initial_output, SampleTime sample_time)
    : Block(std::move(name), "ramp") {
  const size_t n = std::max({slope.size(), start_time.size(), initial_output.size()});
  width_ = static_cast<int>(n);
  slope_ = DeclareParameter("slope", PerChannel(std::move(slope), n, "slope"));
  start_time_ = DeclareParameter("start_time", PerChannel(std::move(start_time), n, "start_time"));
  initial_output_ = DeclareParameter(
      "initial_output", PerChannel(std::move(initial_output), n, "initial_output"));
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
      {"slope", ParamType::kChannels, "any", "1", false, {}, {}, "rate of change, per second"},
      {"start_time", ParamType::kChannels, "s", "0", false, {}, {}, "when the ramp starts"},
      {"initial_output", ParamType::kChannels, "any", "0", false, {}, {}, "value before it"},
      SampleTimeParam("continuous"),
  };
  d.outputs = {{"y", "width", false, "the ramp"}};
  return d;
}

std::unique_ptr<Block> Ramp::Make(const BlockArgs& args) {
  return std::make_unique<Ramp>(args.id(), args.Channels("slope"), args.Channels("start_time"),
                                args.Channels("initial_output"), args.sample_time());
}

void Ramp::CalcOutput(const BlockContext& c, int, double* y) const {
  const double t = c.time();
  const double* slope = c.parameter(slope_);
  const double* start = c.parameter(start_time_);
  const double* initial = c.parameter(initial_output_);
  for (int i = 0; i < width_; ++i)
    y[i] = initial[i] + (t > start[i] ? slope[i] * (t - start[i]) : 0.0);
}

}  // namespace blockflow
