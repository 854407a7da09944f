#include "blockflow/blocks/sources/step.h"

namespace blockflow {

Step::Step(std::string name, std::vector<double> time, std::vector<double> initial,
           std::vector<double> final_value, SampleTime sample_time)
    : Block(std::move(name), "step"), width_(static_cast<int>(final_value.size())) {
  time_ = DeclareParameter("time", std::move(time));
  initial_ = DeclareParameter("initial", std::move(initial));
  final_ = DeclareParameter("final", std::move(final_value));
  DeclareOutputPort("y", width_, {});
  DeclareOutputPort("ydot", width_, {});
  DeclareOutputPort("yddot", width_, {});
  DeclareSampleTime(sample_time);
  DeclareTimeVarying();
}

BlockDescriptor Step::Describe() {
  BlockDescriptor d;
  d.type = "step";
  d.summary = "A step per channel, with its (zero) derivatives";
  d.equations = "y = final if t >= time else initial;  ydot = yddot = 0";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      {"time", ParamType::kChannels, "s", "1", false, {}, {}, "step time"},
      {"initial", ParamType::kChannels, "any", "0", false, {}, {}, "value before the step"},
      {"final", ParamType::kChannels, "any", "1", false, {}, {}, "value from the step on"},
      SampleTimeParam("continuous"),
  };
  d.outputs = {{"y", "width", false, "the step"},
               {"ydot", "width", false, "its derivative (0)"},
               {"yddot", "width", false, "its second derivative (0)"}};
  return d;
}

std::unique_ptr<Block> Step::Make(const BlockArgs& args) {
  return std::make_unique<Step>(args.id(), args.Channels("time"), args.Channels("initial"),
                                args.Channels("final"), args.sample_time());
}

void Step::CalcOutput(const BlockContext& c, int port, double* y) const {
  if (port != 0) {
    for (int i = 0; i < width_; ++i) y[i] = 0.0;
    return;
  }
  const double t = c.time();
  const double* time = c.parameter(time_);
  const double* initial = c.parameter(initial_);
  const double* final_value = c.parameter(final_);
  for (int i = 0; i < width_; ++i)
    y[i] = (t >= time[i] || SameHit(t, time[i])) ? final_value[i] : initial[i];
}

}  // namespace blockflow
