// The recorded past of a signal, for transport_delay and
// variable_transport_delay: a ring buffer of (time, u) points of bounded
// size, allocated once with the context (docs/semantics.md, "Order of
// work": the blocks record at their major-step updates), read by linear
// interpolation. Nothing here allocates after construction.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"
#include "blockflow/engine/param_spec.h"

namespace blockflow {

class InputHistory final : public AbstractState {
 public:
  InputHistory(int capacity, int width);
  std::unique_ptr<AbstractState> Clone() const override {
    return std::make_unique<InputHistory>(*this);
  }

  int capacity() const { return capacity_; }
  int size() const { return count_; }
  void Clear() { head_ = count_ = 0; }
  // Time of point i, 0 the oldest.
  double time(int i) const { return times_[Slot(i)]; }
  const double* value(int i) const { return values_.data() + Slot(i) * width_; }
  double newest_time() const { return time(count_ - 1); }
  const double* newest_value() const { return value(count_ - 1); }

  // Appends (t, u), after the newest point; when full, the oldest point
  // is overwritten (the blocks check first that it is no longer needed).
  void Push(double t, const double* u);

  // y = u(s), every channel, by linear interpolation between the recorded
  // points that bracket s (a binary search), held at the oldest or newest
  // point outside them. Requires size() > 0.
  void Interpolate(double s, double* y) const;

 private:
  int Slot(int i) const {
    const int slot = head_ + i;
    return slot >= capacity_ ? slot - capacity_ : slot;
  }

  int capacity_, width_;
  int head_ = 0, count_ = 0;  // head_: the slot of the oldest point
  std::vector<double> times_;
  std::vector<double> values_;  // capacity_ rows of width_
};

// The two delays' common parameters.
extern const ParamSpec kHistoryBufferSize;
extern const ParamSpec kHistoryRecordStep;
extern const ParamSpec kHistoryInitialOutput;

// The largest buffer_size * width a delay may ask for (64 Mi values, 1 GiB
// with the times): a typing slip such as `buffer_size: 1e12` is refused
// rather than exhausting memory.
constexpr double kMaxHistoryValues = 64.0 * 1024 * 1024;

// Points a history recorded every `record_step` needs to span `delay`: the
// bracket of t - delay for every t up to the next record.
int HistoryPointsNeeded(double delay, double record_step);
// Empty when buffer_size points of `width` channels fit in
// kMaxHistoryValues, else what to say of buffer_size.
std::string HistoryTooWide(int buffer_size, int width);

// The message for a buffer too small: what to raise and to what.
std::string HistoryTooSmall(int buffer_size, const std::string& delay_name, double delay,
                            double record_step);

// "0.5 s", with 6 significant digits, for the delays' messages.
std::string HistorySeconds(double seconds);

// What the two delays are built with besides their delay.
struct HistoryOptions {
  int buffer_size = 1024;
  double record_step = 0.0;  // 0: the delay (or max_delay) / 100
  bool locate_crossings = true;
};
// From a diagram's buffer_size, record_step and zero_crossing.
HistoryOptions HistoryOptionsOf(const BlockArgs& args);

// A block that records its input into an InputHistory, one per context,
// cleared when a run starts: what transport_delay and
// variable_transport_delay share.
class HistoryBlock : public Block {
 public:
  double record_step() const { return record_step_; }

  std::unique_ptr<AbstractState> AllocateAbstractState() const override;
  void SetInitialState(const BlockContext& c, double* x0, double* xd0,
                       AbstractState* abstract) const override;

 protected:
  HistoryBlock(std::string name, std::string type, int width, const HistoryOptions& options)
      : Block(std::move(name), std::move(type)), width_(width), buffer_size_(options.buffer_size) {}

  // Checks buffer_size, sets record_step (options', or span / 100) and
  // checks it, then that buffer_size points of the width fit
  // (HistoryTooWide), that record_step <= span when `within_span`, and that
  // the buffer spans `span` (HistoryTooSmall, naming `span_name`). Throws
  // ParameterError.
  void DeclareHistory(const HistoryOptions& options, const std::string& span_name, double span,
                      bool within_span);

  int width_;
  int buffer_size_;
  double record_step_ = 0.0;
};

}  // namespace blockflow
