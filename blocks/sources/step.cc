#include "blockflow/blocks/sources/step.h"

#include <algorithm>

#include "blockflow/blocks/kernels/step.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kTime{.name = "time",
                      .type = ParamType::kChannels,
                      .unit = "s",
                      .default_value = "1",
                      .doc = "step time"};
const ParamSpec kInitial{.name = "initial",
                         .type = ParamType::kChannels,
                         .unit = "any",
                         .default_value = "0",
                         .doc = "value before the step"};
const ParamSpec kFinal{.name = "final",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .default_value = "1",
                       .doc = "value from the step on"};

}  // namespace

Step::Step(std::string name, std::vector<double> time, std::vector<double> initial,
           std::vector<double> final_value, SampleTime sample_time, bool locate_crossings)
    : Block(std::move(name), "step"),
      width_(static_cast<int>(std::max({time.size(), initial.size(), final_value.size()}))) {
  time_ = DeclareParameter(kTime, std::move(time), width_);
  initial_ = DeclareParameter(kInitial, std::move(initial), width_);
  final_ = DeclareParameter(kFinal, std::move(final_value), width_);
  DeclareOutputPort("y", width_, {});
  DeclareOutputPort("ydot", width_, {});
  DeclareOutputPort("yddot", width_, {});
  DeclareSampleTime(sample_time);
  DeclareTimeVarying();
  DeclareZeroCrossings(std::vector<int>(width_, 1), width_, locate_crossings);
}

BlockDescriptor Step::Describe() {
  BlockDescriptor d;
  d.type = "step";
  d.summary = "A step per channel, with its (zero) derivatives";
  d.equations = "y = final if t >= time else initial;  ydot = yddot = 0";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kTime,
      kInitial,
      kFinal,
      SampleTimeParam("continuous"),
      ZeroCrossingParam(),
  };
  d.outputs = {{.name = "y", .width = "width", .doc = "the step"},
               {.name = "ydot", .width = "width", .doc = "its derivative (0)"},
               {.name = "yddot", .width = "width", .doc = "its second derivative (0)"}};
  return d;
}

std::unique_ptr<Block> Step::Make(const BlockArgs& args) {
  return std::make_unique<Step>(args.id(), args.Channels(kTime.name), args.Channels(kInitial.name),
                                args.Channels(kFinal.name), args.sample_time(), ZeroCrossingLocated(args));
}

void Step::CalcOutput(const BlockContext& c, int port, double* y) const {
  kernels::StepOutput(port, width_, c.parameter(initial_), c.parameter(final_), c.mode(), y);
}

bool Step::EmitOutput(BlockCode& code, int port) const {
  code.UseKernel("blocks/kernels/step.h");
  code.Statement("blockflow::kernels::StepOutput(" + BlockCode::Int(port) + ", " + BlockCode::Int(width_) + ", " +
                 code.parameter(initial_) + ", " + code.parameter(final_) + ", " + code.mode() + ", " +
                 code.output(port) + ")");
  return true;
}

void Step::CalcZeroCrossings(const BlockContext& c, double* g) const {
  const double t = c.time();
  const double* time = c.parameter(time_);
  // Within 1e-12 of the step time is at it (a hit that rounding put a hair
  // before it reaches it).
  for (int i = 0; i < width_; ++i) g[i] = SameHit(t, time[i]) ? 0.0 : t - time[i];
}

bool Step::ZeroCrossingsSpent(const BlockContext& c) const {
  const double t = c.time();
  const double* time = c.parameter(time_);
  for (int i = 0; i < width_; ++i)
    if (!(t > time[i]) || SameHit(t, time[i])) return false;
  return true;
}

void Step::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  const double t = c.time();
  const double* time = c.parameter(time_);
  for (int i = 0; i < width_; ++i) {
    if (!crossed) mode[i] = (t >= time[i] || SameHit(t, time[i])) ? 1.0 : 0.0;
    else if (crossed[i] > 0) mode[i] = 1.0;
  }
}

}  // namespace blockflow
