// The kernel of sum (blocks/math/sum.h), for its Calc method and for
// compiled diagrams (docs/compiled.md): y is cleared, then each input is
// added with its sign (+1 or -1), in the order of the inputs. One call per
// input, since the number of inputs is the block's own.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void SumClear(int width, double* y) {
  for (int i = 0; i < width; ++i) y[i] = 0.0;
}

BLOCKFLOW_KERNEL void SumAccumulate(int width, double sign, const double* u, double* y) {
  for (int i = 0; i < width; ++i) y[i] += sign * u[i];
}

}  // namespace blockflow::kernels
