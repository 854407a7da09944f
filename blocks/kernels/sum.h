// The kernel of sum (blocks/math/sum.h), for its Calc method and for
// compiled diagrams (docs/compiled.md): y is the first input with its sign
// (+1 or -1), then each other input is added with its, in the order of the
// inputs (not 0 + the first: an addition a compiler may not drop, since
// 0 + -0 is +0). One call per input, since the number of inputs is the
// block's own.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void SumClear(int width, double* y) {
  for (int i = 0; i < width; ++i) y[i] = 0.0;
}

BLOCKFLOW_KERNEL void SumStart(int width, double sign, const double* u, double* y) {
  for (int i = 0; i < width; ++i) y[i] = sign * u[i];
}

BLOCKFLOW_KERNEL void SumAccumulate(int width, double sign, const double* u, double* y) {
  for (int i = 0; i < width; ++i) y[i] += sign * u[i];
}

}  // namespace blockflow::kernels
