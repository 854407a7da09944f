#include "blockflow/blocks/sources/pulse_generator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "blockflow/blocks/kernels/pulse_generator.h"
#include "blockflow/blocks/sources/time_events.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kAmplitude{.name = "amplitude",
                           .type = ParamType::kChannels,
                           .unit = "any",
                           .default_value = "1",
                           .doc = "value during a pulse (0 between pulses)"};
const ParamSpec kPeriod{.name = "period",
                        .type = ParamType::kChannels,
                        .unit = "s",
                        .default_value = "10",
                        .constraint = Constraint::Positive(),
                        .doc = "time from one rising edge to the next"};
const ParamSpec kWidthPercent{.name = "width_percent",
                              .type = ParamType::kChannels,
                              .default_value = "5",
                              .constraint = Constraint::Range(0, 100),
                              .doc = "pulse width in percent of the period, 0 < width_percent < 100"};
const ParamSpec kDelay{.name = "delay",
                       .type = ParamType::kChannels,
                       .unit = "s",
                       .default_value = "0",
                       .doc = "phase delay: the first rising edge (the output is 0 before it)"};

}  // namespace

PulseGenerator::PulseGenerator(std::string name, Pulses p, SampleTime sample_time, bool locate_crossings)
    : Block(std::move(name), "pulse_generator") {
  width_ = static_cast<int>(
      std::max({p.amplitude.size(), p.period.size(), p.width_percent.size(), p.delay.size()}));
  amplitude_ = DeclareParameter(kAmplitude, std::move(p.amplitude), width_);
  period_ = DeclareParameter(kPeriod, std::move(p.period), width_);
  width_percent_ = DeclareParameter(kWidthPercent, std::move(p.width_percent), width_);
  delay_ = DeclareParameter(kDelay, std::move(p.delay), width_);
  for (int i = 0; i < width_; ++i) {
    const double w = parameter(width_percent_).value[i];
    if (!(w > 0.0 && w < 100.0)) {
      std::ostringstream got;
      got << w;
      FailParameter(kWidthPercent, ErrorKind::kOutOfRange,
                    "must be > 0 and < 100 (a pulse that never falls or never rises is a constant), got " +
                        got.str() + " in channel " + std::to_string(i));
    }
  }
  DeclareOutputPort("y", width_, /* feedthrough = */ {});
  DeclareSampleTime(sample_time);
  DeclareTimeVarying();
  DeclareZeroCrossings(std::vector<int>(width_, 0), time_events::kModesPerChannel * width_,
                       locate_crossings);
}

BlockDescriptor PulseGenerator::Describe() {
  BlockDescriptor d;
  d.type = "pulse_generator";
  d.summary = "Rectangular pulses in time, edges located exactly";
  d.equations =
      "y = amplitude for delay + k period <= t < delay + k period + period width_percent/100 "
      "(k = 0, 1, ...), else 0";
  d.width_rule = WidthRule::kChannels;
  d.params = {kAmplitude, kPeriod, kWidthPercent, kDelay, SampleTimeParam("continuous"),
              ZeroCrossingParam()};
  d.outputs = {{.name = "y", .width = "width", .doc = "the pulses"}};
  return d;
}

std::unique_ptr<Block> PulseGenerator::Make(const BlockArgs& args) {
  Pulses p{args.Channels(kAmplitude.name), args.Channels(kPeriod.name), args.Channels(kWidthPercent.name),
           args.Channels(kDelay.name)};
  return std::make_unique<PulseGenerator>(args.id(), std::move(p), args.sample_time(),
                                          ZeroCrossingLocated(args));
}

double PulseGenerator::EdgeTime(const BlockContext& c, int i, double m) const {
  const double period = c.parameter(period_)[i];
  const double k = std::floor(m / 2.0);
  const double rise = c.parameter(delay_)[i] + k * period;
  return std::fmod(m, 2.0) == 0.0 ? rise : rise + period * c.parameter(width_percent_)[i] / 100.0;
}

double PulseGenerator::EdgesReached(const BlockContext& c, int i, double t) const {
  const double delay = c.parameter(delay_)[i];
  if (!time_events::Reached(t, delay)) return 0.0;
  // k: the last rising edge reached; floor's rounding is corrected by one.
  double k = std::max(0.0, std::floor((t - delay) / c.parameter(period_)[i]));
  if (time_events::Reached(t, EdgeTime(c, i, 2.0 * k + 2.0))) k += 1.0;
  else if (k > 0.0 && !time_events::Reached(t, EdgeTime(c, i, 2.0 * k))) k -= 1.0;
  return 2.0 * k + (time_events::Reached(t, EdgeTime(c, i, 2.0 * k + 1.0)) ? 2.0 : 1.0);
}

void PulseGenerator::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::PulseGeneratorOutput(width_, time_events::kModesPerChannel, c.parameter(amplitude_), c.mode(), y);
}

bool PulseGenerator::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/pulse_generator.h");
  code.Statement("blockflow::kernels::PulseGeneratorOutput(" + BlockCode::Int(width_) + ", " +
                 BlockCode::Int(time_events::kModesPerChannel) + ", " + code.parameter(amplitude_) + ", " +
                 code.mode() + ", " + code.output(0) + ")");
  return true;
}

void PulseGenerator::CalcZeroCrossings(const BlockContext& c, double* g) const {
  const double t = c.time();
  for (int i = 0; i < width_; ++i) {
    const double* mode = c.mode() + time_events::kModesPerChannel * i;
    g[i] = time_events::Function(t, EdgeTime(c, i, mode[0]), mode);
  }
}

void PulseGenerator::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  const double t = c.time();
  for (int i = 0; i < width_; ++i)
    time_events::Update(crossed ? crossed + i : nullptr, EdgesReached(c, i, t),
                        mode + time_events::kModesPerChannel * i);
}

}  // namespace blockflow
