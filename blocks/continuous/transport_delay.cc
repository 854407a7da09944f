#include "blockflow/blocks/continuous/transport_delay.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "blockflow/blocks/continuous/input_history.h"

namespace blockflow {

namespace {

const ParamSpec kDelay{.name = "delay",
                       .type = ParamType::kReal,
                       .unit = "s",
                       .required = true,
                       .constraint = Constraint::Positive(),
                       .doc = "the dead time; at least record_step"};

}  // namespace

TransportDelay::TransportDelay(std::string name, double delay, std::vector<double> initial_output,
                               int width, Options options)
    : HistoryBlock(std::move(name), "transport_delay", width, options) {
  delay_ = DeclareParameter(kDelay, delay);
  initial_output_ = DeclareParameter(kHistoryInitialOutput, std::move(initial_output), width);
  DeclareHistory(options, "delay", delay, /* within_span = */ true);
  DeclareInputPort("u", width);
  DeclareOutputPort("y", width, /* feedthrough = */ {});
  DeclareSampleTime(SampleTime::Continuous());
  DeclareTimeVarying();
  DeclareZeroCrossings({+1}, /* num_modes = */ 1, options.locate_crossings);
  DeclareMajorStepUpdate(record_step_);
}

BlockDescriptor TransportDelay::Describe() {
  BlockDescriptor d;
  d.type = "transport_delay";
  d.summary = "Fixed time delay of a continuous signal, from an interpolated history buffer";
  d.equations =
      "y(t) = initial_output for t < delay,  y(t) = u~(t - delay) for t >= delay;  "
      "u~ interpolates linearly the input recorded at t = k * record_step, "
      "|y - u(t - delay)| <= record_step^2 / 8 * max|u''|";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kDelay, kHistoryInitialOutput, kHistoryBufferSize, kHistoryRecordStep,
              ZeroCrossingParam()};
  d.inputs = {{.name = "u", .width = "width"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "u delayed (no direct feedthrough)"}};
  return d;
}

std::unique_ptr<Block> TransportDelay::Make(const BlockArgs& args) {
  return std::make_unique<TransportDelay>(args.id(), args.Real(kDelay.name),
                                          args.Channels(kHistoryInitialOutput.name), args.width(),
                                          HistoryOptionsOf(args));
}

void TransportDelay::CalcOutput(const BlockContext& c, int, double* y) const {
  const auto& history = *static_cast<const InputHistory*>(c.abstract_state());
  if (c.mode()[0] == 0.0 || history.size() == 0) {
    const double* initial = c.parameter(initial_output_);
    std::copy(initial, initial + width_, y);
    return;
  }
  history.Interpolate(c.time() - c.scalar_parameter(delay_), y);
}

void TransportDelay::CalcZeroCrossings(const BlockContext& c, double* g) const {
  g[0] = c.time() - c.scalar_parameter(delay_);
}

void TransportDelay::UpdateModes(const BlockContext& c, const int* crossed, double* mode,
                                 double*) const {
  if (!crossed) mode[0] = c.time() >= c.scalar_parameter(delay_) ? 1.0 : 0.0;
  else if (crossed[0] > 0) mode[0] = 1.0;
}

void TransportDelay::CalcMajorStepUpdate(const BlockContext& c, AbstractState* abstract) const {
  auto& history = *static_cast<InputHistory*>(abstract);
  const double t = c.time();
  const double delay = c.scalar_parameter(delay_);
  if (history.size() == 0) {
    // The first record, at t = 0: the delay in the context (a run may
    // have set another than the diagram's) must fit the buffer.
    if (record_step_ > delay)
      throw std::invalid_argument("delay = " + HistorySeconds(delay) + " is below record_step = " +
                                  HistorySeconds(record_step_) + "; give a record_step <= delay");
    if (HistoryPointsNeeded(delay, record_step_) > buffer_size_)
      throw std::invalid_argument(HistoryTooSmall(buffer_size_, "delay", delay, record_step_));
  } else if (history.size() == history.capacity() && history.time(1) > t - delay) {
    // Overwriting the oldest point would lose the bracket of t - delay.
    throw std::runtime_error(HistoryTooSmall(buffer_size_, "delay", delay, record_step_));
  }
  history.Push(t, c.input(0));
}

}  // namespace blockflow
