#include "blockflow/blocks/continuous/variable_transport_delay.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "blockflow/blocks/continuous/input_history.h"

namespace blockflow {

namespace {

const ParamSpec kMaxDelay{.name = "max_delay",
                          .type = ParamType::kReal,
                          .unit = "s",
                          .required = true,
                          .constraint = Constraint::Positive(),
                          .doc = "the delay input is clipped to [0, max_delay]; sizes the buffer"};

}  // namespace

VariableTransportDelay::VariableTransportDelay(std::string name, double max_delay,
                                               std::vector<double> initial_output, int width,
                                               Options options)
    : HistoryBlock(std::move(name), "variable_transport_delay", width, options), max_delay_(max_delay) {
  CheckedParameter(kMaxDelay, {max_delay});
  initial_output_ = DeclareParameter(kHistoryInitialOutput, std::move(initial_output), width);
  DeclareHistory(options, "max_delay", max_delay, /* within_span = */ false);
  const int u = DeclareInputPort("u", width);
  const int delay = DeclareInputPort("delay", 1);
  DeclareOutputPort("y", width, {u, delay});
  DeclareSampleTime(SampleTime::Continuous());
  DeclareTimeVarying();
  DeclareZeroCrossings({0}, /* num_modes = */ 1, options.locate_crossings);
  DeclareMajorStepUpdate(record_step_);
}

BlockDescriptor VariableTransportDelay::Describe() {
  BlockDescriptor d;
  d.type = "variable_transport_delay";
  d.summary = "Time delay given by an input, clipped to [0, max_delay], from an interpolated history buffer";
  d.equations =
      "d = clamp(delay, 0, max_delay);  y(t) = initial_output for t - d < 0, else u~(t - d);  "
      "u~ interpolates linearly the input recorded at t = k * record_step and the current input, "
      "|y - u(t - d)| <= record_step^2 / 8 * max|u''|";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kMaxDelay, kHistoryInitialOutput, kHistoryBufferSize, kHistoryRecordStep,
              ZeroCrossingParam()};
  d.inputs = {{.name = "u", .width = "width"},
              {.name = "delay", .width = "1", .doc = "the delay in s, for every channel"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "u delayed (direct feedthrough: the delay may be 0)"}};
  return d;
}

std::unique_ptr<Block> VariableTransportDelay::Make(const BlockArgs& args) {
  return std::make_unique<VariableTransportDelay>(args.id(), args.Real(kMaxDelay.name),
                                                  args.Channels(kHistoryInitialOutput.name),
                                                  args.width(), HistoryOptionsOf(args));
}

double VariableTransportDelay::DelayedTime(const BlockContext& c) const {
  const double d = c.input(1)[0];
  // A NaN delay stays NaN, and the output check names this block.
  return c.time() - (d < 0.0 ? 0.0 : d > max_delay_ ? max_delay_ : d);
}

void VariableTransportDelay::CalcOutput(const BlockContext& c, int, double* y) const {
  const auto& history = *static_cast<const InputHistory*>(c.abstract_state());
  if (c.mode()[0] == 0.0) {
    const double* initial = c.parameter(initial_output_);
    std::copy(initial, initial + width_, y);
    return;
  }
  const double s = std::max(DelayedTime(c), 0.0);
  const double* u = c.input(0);
  if (history.size() > 0 && s < history.newest_time()) {
    history.Interpolate(s, y);
    return;
  }
  // Past the newest record (or before the first): toward the current input.
  const double r = history.size() > 0 ? history.newest_time() : c.time();
  const double span = c.time() - r;
  if (!(span > 0.0)) {
    std::copy(u, u + width_, y);
    return;
  }
  const double w = (s - r) / span;
  const double* a = history.newest_value();
  for (int i = 0; i < width_; ++i) y[i] = a[i] + w * (u[i] - a[i]);
}

void VariableTransportDelay::CalcZeroCrossings(const BlockContext& c, double* g) const {
  g[0] = DelayedTime(c);
}

void VariableTransportDelay::UpdateModes(const BlockContext& c, const int* crossed, double* mode,
                                         double*) const {
  if (!crossed) mode[0] = DelayedTime(c) >= 0.0 ? 1.0 : 0.0;
  else if (crossed[0] != 0) mode[0] = crossed[0] > 0 ? 1.0 : 0.0;
}

void VariableTransportDelay::CalcMajorStepUpdate(const BlockContext& c, AbstractState* abstract) const {
  auto& history = *static_cast<InputHistory*>(abstract);
  const double t = c.time();
  // Overwriting the oldest point would lose the bracket of t - max_delay.
  if (history.size() == history.capacity() && history.time(1) > t - max_delay_)
    throw std::runtime_error(HistoryTooSmall(buffer_size_, "max_delay", max_delay_, record_step_));
  history.Push(t, c.input(0));
}

}  // namespace blockflow
