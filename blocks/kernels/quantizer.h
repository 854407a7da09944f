// The kernel of quantizer (blocks/nonlinear/quantizer.h), for its Calc
// method and for compiled diagrams (docs/compiled.md): the mode of a
// channel is its level n, y = q n.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void QuantizerOutput(int width, const double* interval, const double* level, double* y) {
  for (int i = 0; i < width; ++i) y[i] = interval[i] * level[i];
}

}  // namespace blockflow::kernels
