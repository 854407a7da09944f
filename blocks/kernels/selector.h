// The kernel of selector (blocks/math/selector.h), for its Calc method and
// for compiled diagrams (docs/compiled.md): y[j] = u[indices[j]].
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void SelectorOutput(int size, const int* indices, const double* u, double* y) {
  for (int j = 0; j < size; ++j) y[j] = u[indices[j]];
}

}  // namespace blockflow::kernels
