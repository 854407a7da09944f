// The kernel of min_max (blocks/math/min_max.h), for its Calc method and
// for compiled diagrams (docs/compiled.md). The mode of an output element
// is the index of the candidate it passes: with one input an element of
// u, else an input, so that each input is one call (the number of inputs
// is the block's own) and sets the elements that select it.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void MinMaxOfElements(const double* mode, const double* u, double* y) {
  y[0] = u[static_cast<int>(mode[0])];
}

BLOCKFLOW_KERNEL void MinMaxPick(int input, int width, const double* mode, const double* u, double* y) {
  for (int j = 0; j < width; ++j)
    if (static_cast<int>(mode[j]) == input) y[j] = u[j];
}

}  // namespace blockflow::kernels
