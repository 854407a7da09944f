// transport_delay: y(t) = u(t - delay), initial_output before (Simulink's
// Transport Delay).
//
//   u (width)  ->  y (width), no direct feedthrough (delay > 0)
//
//   y(t) = initial_output                 for t < delay
//   y(t) = u~(t - delay)                  for t >= delay
//
// u~ is the input recorded at the times r_k = k * record_step (major steps
// the block adds; docs/semantics.md, "Order of work") and interpolated
// linearly between them, from a ring buffer of buffer_size points
// allocated with the context. Accuracy: for an input with a bounded second
// derivative, |y(t) - u(t - delay)| <= record_step^2 / 8 * max |u''|; a
// jump of u at a major step appears in y as a ramp over one record_step.
// record_step <= delay, so that t - delay never lies past the newest
// record, and buffer_size >= ceil(delay / record_step) + 2: a diagram
// that breaks either is refused at the parameter, naming the size to
// raise; a delay a run sets in the context (a sweep, a tune) that breaks
// either stops the run at t = 0 with a SimulationError naming the block
// and the size to raise. Nothing is ever overwritten that t - delay may
// still need. One zero crossing, t - delay rising, locates the switch from
// initial_output to the recorded input; the mode says which applies.
#pragma once

#include <memory>
#include <vector>

#include "blockflow/blocks/continuous/input_history.h"
#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class TransportDelay final : public HistoryBlock {
 public:
  using Options = HistoryOptions;
  TransportDelay(std::string name, double delay, std::vector<double> initial_output, int width,
                 Options options);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;
  void CalcMajorStepUpdate(const BlockContext& c, AbstractState* abstract) const override;

 private:
  int delay_, initial_output_;
};

}  // namespace blockflow
