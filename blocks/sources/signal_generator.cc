#include "blockflow/blocks/sources/signal_generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "blockflow/blocks/kernels/signal_generator.h"
#include "blockflow/blocks/sources/time_events.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kWave{.name = "wave",
                      .type = ParamType::kChoice,
                      .default_value = "sine",
                      .choices = {"sine", "square", "sawtooth"},
                      .doc = "the waveform"};
const ParamSpec kAmplitude{.name = "amplitude",
                           .type = ParamType::kChannels,
                           .unit = "any",
                           .default_value = "1",
                           .doc = "peak value"};
const ParamSpec kFrequency{.name = "frequency",
                           .type = ParamType::kChannels,
                           .default_value = "1",
                           .constraint = Constraint::Positive(),
                           .doc = "frequency, in the unit `units` names"};
const ParamSpec kUnits{.name = "units",
                       .type = ParamType::kChoice,
                       .default_value = "Hz",
                       .choices = {"Hz", "rad/s"},
                       .doc = "the unit of frequency: Hz (f) or rad/s (w = 2 pi f)"};

}  // namespace

SignalGenerator::SignalGenerator(std::string name, Wave wave, std::vector<double> amplitude,
                                 std::vector<double> frequency, bool rad_per_s, SampleTime sample_time,
                                 bool locate_crossings)
    : Block(std::move(name), "signal_generator"),
      wave_(wave),
      hz_per_unit_(rad_per_s ? 0.5 / std::numbers::pi : 1.0) {
  width_ = static_cast<int>(std::max(amplitude.size(), frequency.size()));
  amplitude_ = DeclareParameter(kAmplitude, std::move(amplitude), width_);
  frequency_ = DeclareParameter(kFrequency, std::move(frequency), width_);
  DeclareOutputPort("y", width_, /* feedthrough = */ {});
  DeclareSampleTime(sample_time);
  DeclareTimeVarying();
  if (wave_ != Wave::kSine)
    DeclareZeroCrossings(std::vector<int>(width_, 0), time_events::kModesPerChannel * width_,
                         locate_crossings);
}

BlockDescriptor SignalGenerator::Describe() {
  BlockDescriptor d;
  d.type = "signal_generator";
  d.summary = "Sine, square or sawtooth wave; the square's and sawtooth's jumps located exactly";
  d.equations =
      "sine: y = A sin(2 pi f t);  square: y = A if frac(f t) < 1/2 else -A;\n"
      "sawtooth: y = 2 A (f t - floor(f t + 1/2));  f = frequency (Hz) or frequency / (2 pi) (rad/s)";
  d.width_rule = WidthRule::kChannels;
  d.params = {kWave, kAmplitude, kFrequency, kUnits, SampleTimeParam("continuous"), ZeroCrossingParam()};
  d.outputs = {{.name = "y", .width = "width", .doc = "the wave"}};
  return d;
}

std::unique_ptr<Block> SignalGenerator::Make(const BlockArgs& args) {
  const std::string wave = args.Choice(kWave.name);
  return std::make_unique<SignalGenerator>(
      args.id(), wave == "square" ? Wave::kSquare : wave == "sawtooth" ? Wave::kSawtooth : Wave::kSine,
      args.Channels(kAmplitude.name), args.Channels(kFrequency.name), args.Choice(kUnits.name) == "rad/s",
      args.sample_time(), ZeroCrossingLocated(args));
}

double SignalGenerator::EventTime(const BlockContext& c, int i, double m) const {
  const double period = 1.0 / (hz_per_unit_ * c.parameter(frequency_)[i]);
  return wave_ == Wave::kSquare ? (m + 1.0) * period / 2.0 : (m + 0.5) * period;
}

double SignalGenerator::EventsReached(const BlockContext& c, int i, double t) const {
  const double f = hz_per_unit_ * c.parameter(frequency_)[i];
  // From an estimate a little short of it (floor's rounding), counted on.
  const double estimate = wave_ == Wave::kSquare ? std::floor(2.0 * f * t) : std::floor(f * t + 0.5);
  double m = std::max(0.0, estimate - 2.0);
  // A few steps at most (far out, where m + 1 == m, it stops all the same).
  for (int step = 0; step < 4 && time_events::Reached(t, EventTime(c, i, m)); ++step) m += 1.0;
  return m;
}

void SignalGenerator::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::SignalGeneratorOutput(static_cast<int>(wave_), width_, time_events::kModesPerChannel, hz_per_unit_,
                                 c.time(), c.parameter(amplitude_), c.parameter(frequency_), c.mode(), y);
}

bool SignalGenerator::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/signal_generator.h");
  code.Statement("blockflow::kernels::SignalGeneratorOutput(" + BlockCode::Int(static_cast<int>(wave_)) + ", " +
                 BlockCode::Int(width_) + ", " + BlockCode::Int(time_events::kModesPerChannel) + ", " +
                 BlockCode::Real(hz_per_unit_) + ", " + BlockCode::time() + ", " + code.parameter(amplitude_) +
                 ", " + code.parameter(frequency_) + ", " + code.mode() + ", " + code.output(0) + ")");
  return true;
}

void SignalGenerator::CalcZeroCrossings(const BlockContext& c, double* g) const {
  const double t = c.time();
  for (int i = 0; i < width_; ++i) {
    const double* mode = c.mode() + time_events::kModesPerChannel * i;
    g[i] = time_events::Function(t, EventTime(c, i, mode[0]), mode);
  }
}

void SignalGenerator::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  const double t = c.time();
  for (int i = 0; i < width_; ++i)
    time_events::Update(crossed ? crossed + i : nullptr, EventsReached(c, i, t),
                        mode + time_events::kModesPerChannel * i);
}

}  // namespace blockflow
