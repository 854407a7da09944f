#include "blockflow/blocks/nonlinear/backlash.h"

#include <algorithm>

namespace blockflow {

namespace {
const ParamSpec kDeadband{.name = "deadband",
                          .type = ParamType::kChannels,
                          .unit = "any",
                          .default_value = "1",
                          .constraint = Constraint::NonNegative(),
                          .doc = "deadband width: the play, centred on the output (>= 0)"};
const ParamSpec kInitial{.name = "initial",
                         .type = ParamType::kChannels,
                         .unit = "any",
                         .default_value = "0",
                         .doc = "the output before the first sample, y[-1]"};
}  // namespace

Backlash::Backlash(std::string name, std::vector<double> deadband, std::vector<double> initial,
                   int width, SampleTime sample_time)
    : Block(std::move(name), "backlash"), width_(width) {
  if (sample_time.is_continuous() || sample_time.is_constant())
    FailParameter("sample_time", ErrorKind::kSampleTime,
                  "a backlash is sampled: give it a period in s or 'inherited', not '" +
                      sample_time.ToString() + "'");
  deadband_ = DeclareParameter(kDeadband, std::move(deadband), width);
  initial_ = DeclareParameter(kInitial, std::move(initial), width);
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
  DeclareDiscreteState(width, initial_);
  DeclareSampleTime(sample_time);
}

BlockDescriptor Backlash::Describe() {
  BlockDescriptor d;
  d.type = "backlash";
  d.summary = "Play of a deadband between input and output (sampled)";
  d.equations =
      "y[k] = clamp(y[k-1], u[k] - deadband/2, u[k] + deadband/2),  y[-1] = initial "
      "(disengaged: y holds; engaged: y = u -+ deadband/2)";
  d.width_rule = WidthRule::kFromInput;
  ParamSpec st = SampleTimeParam("", "the period in s, [period, offset], or inherited");
  st.required = true;
  d.params = {kDeadband, kInitial, st};
  d.inputs = {{.name = "u", .width = "width", .doc = "the driving side"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "the driven side"}};
  return d;
}

std::unique_ptr<Block> Backlash::Make(const BlockArgs& args) {
  return std::make_unique<Backlash>(args.id(), args.Channels(kDeadband.name),
                                    args.Channels(kInitial.name), args.width(), args.sample_time());
}

void Backlash::CalcOutput(const BlockContext& c, int, double* y) const {
  const double* u = c.input(0);
  const double* previous = c.discrete_state();
  const double* deadband = c.parameter(deadband_);
  for (int i = 0; i < width_; ++i) {
    const double half = 0.5 * deadband[i];
    y[i] = std::min(std::max(previous[i], u[i] - half), u[i] + half);
  }
}

void Backlash::CalcDiscreteUpdate(const BlockContext& c, double* xd_next, AbstractState*) const {
  CalcOutput(c, 0, xd_next);
}

}  // namespace blockflow
