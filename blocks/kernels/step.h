// The kernel of step (blocks/sources/step.h), for its Calc method and for
// compiled diagrams (docs/paper_blocks.md#step): channel i is final once
// its mode (docs/semantics.md, "Zero crossings and modes") says the step
// time was reached, else initial; ydot and yddot are 0.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

// Output `port`: 0 y, 1 ydot, 2 yddot.
BLOCKFLOW_KERNEL void StepOutput(int port, int width, const double* initial, const double* final_value,
                       const double* mode, double* y) {
  if (port != 0) {
    for (int i = 0; i < width; ++i) y[i] = 0.0;
    return;
  }
  for (int i = 0; i < width; ++i) y[i] = mode[i] > 0.0 ? final_value[i] : initial[i];
}

}  // namespace blockflow::kernels
