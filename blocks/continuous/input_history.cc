#include "blockflow/blocks/continuous/input_history.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace blockflow {

const ParamSpec kHistoryBufferSize{
    .name = "buffer_size",
    .type = ParamType::kInt,
    .default_value = "1024",
    .constraint = Constraint::Range(3, 1e9),
    .doc = "recorded points kept (allocated once); at least ceil(delay / record_step) + 2"};
const ParamSpec kHistoryRecordStep{
    .name = "record_step",
    .type = ParamType::kReal,
    .unit = "s",
    .constraint = Constraint::Positive(),
    .doc = "the input is recorded at the times k * record_step (major steps); "
           "default: a hundredth of the diagram's delay (max_delay)"};
const ParamSpec kHistoryInitialOutput{.name = "initial_output",
                                      .type = ParamType::kChannels,
                                      .unit = "any",
                                      .default_value = "0",
                                      .doc = "y while t - delay < 0"};

InputHistory::InputHistory(int capacity, int width)
    : capacity_(capacity), width_(width),
      times_(static_cast<size_t>(capacity), 0.0),
      values_(static_cast<size_t>(capacity) * static_cast<size_t>(width), 0.0) {}

void InputHistory::Push(double t, const double* u) {
  int slot;
  if (count_ < capacity_) {
    slot = Slot(count_);
    ++count_;
  } else {
    slot = head_;
    head_ = head_ + 1 == capacity_ ? 0 : head_ + 1;
  }
  times_[slot] = t;
  std::copy(u, u + width_, values_.data() + static_cast<size_t>(slot) * width_);
}

void InputHistory::Interpolate(double s, double* y) const {
  const int last = count_ - 1;
  if (s <= time(0) || last == 0) {
    std::copy(value(0), value(0) + width_, y);
    return;
  }
  if (s >= time(last)) {
    std::copy(value(last), value(last) + width_, y);
    return;
  }
  // time(lo) <= s < time(hi).
  int lo = 0, hi = last;
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    if (time(mid) <= s) lo = mid;
    else hi = mid;
  }
  const double w = (s - time(lo)) / (time(hi) - time(lo));
  const double* a = value(lo);
  const double* b = value(hi);
  for (int i = 0; i < width_; ++i) y[i] = a[i] + w * (b[i] - a[i]);
}

int HistoryPointsNeeded(double delay, double record_step) {
  return static_cast<int>(std::min(std::ceil(delay / record_step) + 2.0, 2e9));
}

std::string HistoryTooSmall(int buffer_size, const std::string& delay_name, double delay,
                            double record_step) {
  std::ostringstream os;
  os.precision(6);
  os << "buffer_size = " << buffer_size << " points cannot hold " << delay_name << " = " << delay
     << " s of input recorded every record_step = " << record_step << " s: that needs "
     << HistoryPointsNeeded(delay, record_step) << " points; raise buffer_size to at least "
     << HistoryPointsNeeded(delay, record_step) << ", or record_step to at least "
     << delay / (buffer_size - 2) << " s";
  return os.str();
}

std::string HistoryTooWide(int buffer_size, int width) {
  if (static_cast<double>(buffer_size) * width <= kMaxHistoryValues) return "";
  return "times the width " + std::to_string(width) + " is above the " +
         std::to_string(static_cast<long long>(kMaxHistoryValues)) + " recorded values a delay may keep";
}

std::string HistorySeconds(double seconds) {
  std::ostringstream os;
  os.precision(6);
  os << seconds << " s";
  return os.str();
}

HistoryOptions HistoryOptionsOf(const BlockArgs& args) {
  HistoryOptions o;
  o.buffer_size = args.Int(kHistoryBufferSize.name);
  o.record_step = args.Has(kHistoryRecordStep.name) ? args.Real(kHistoryRecordStep.name) : 0.0;
  o.locate_crossings = ZeroCrossingLocated(args);
  return o;
}

std::unique_ptr<AbstractState> HistoryBlock::AllocateAbstractState() const {
  return std::make_unique<InputHistory>(buffer_size_, width_);
}

void HistoryBlock::SetInitialState(const BlockContext&, double*, double*, AbstractState* abstract) const {
  static_cast<InputHistory*>(abstract)->Clear();
}

void HistoryBlock::DeclareHistory(const HistoryOptions& options, const std::string& span_name, double span,
                                  bool within_span) {
  CheckedParameter(kHistoryBufferSize, {static_cast<double>(buffer_size_)});
  record_step_ = options.record_step > 0.0 ? options.record_step : span / 100.0;
  CheckedParameter(kHistoryRecordStep, {record_step_});
  if (std::string problem = HistoryTooWide(buffer_size_, width_); !problem.empty())
    FailParameter(kHistoryBufferSize, ErrorKind::kOutOfRange, problem);
  if (within_span && record_step_ > span)
    FailParameter(kHistoryRecordStep, ErrorKind::kOutOfRange,
                  HistorySeconds(record_step_) + " is above " + span_name + " = " + HistorySeconds(span) +
                      ": t - " + span_name + " would lie past the newest record");
  if (HistoryPointsNeeded(span, record_step_) > buffer_size_)
    FailParameter(kHistoryBufferSize, ErrorKind::kOutOfRange,
                  HistoryTooSmall(buffer_size_, span_name, span, record_step_));
}

}  // namespace blockflow
