// variable_transport_delay: y(t) = u(t - d(t)), d(t) = clamp(delay(t), 0,
// max_delay) from the second input (Simulink's Variable Transport Delay,
// variable time delay).
//
//   u (width), delay (1)  ->  y (width), direct feedthrough from both
//
//   y(t) = initial_output                  for t - d(t) < 0
//   y(t) = u~(t - d(t))                    otherwise
//
// u~ is the input recorded at the times k * record_step (major steps the
// block adds) in a ring buffer of buffer_size points, interpolated
// linearly; past the newest record r it interpolates between (r, u(r)) and
// the current input (t, u(t)), so d = 0 gives y = u. Accuracy as
// transport_delay's: |y - u(t - d)| <= record_step^2 / 8 * max |u''|.
// buffer_size >= ceil(max_delay / record_step) + 2. One zero crossing,
// t - d(t) (either way), locates the switch between initial_output and the
// recorded input.
#pragma once

#include <memory>
#include <vector>

#include "blockflow/blocks/continuous/input_history.h"
#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class VariableTransportDelay final : public HistoryBlock {
 public:
  using Options = HistoryOptions;
  VariableTransportDelay(std::string name, double max_delay, std::vector<double> initial_output,
                         int width, Options options);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;
  void CalcMajorStepUpdate(const BlockContext& c, AbstractState* abstract) const override;

 private:
  // t - d(t), d clipped to [0, max_delay].
  double DelayedTime(const BlockContext& c) const;

  double max_delay_;
  int initial_output_;
};

}  // namespace blockflow
