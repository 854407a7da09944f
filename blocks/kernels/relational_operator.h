// The kernel of relational_operator (blocks/math/relational_operator.h),
// for its Calc method and for compiled diagrams (docs/compiled.md): an
// ordering (<, <=, >, >=) passes its held result, the mode; == and ~=
// (not_equal) compare u1 with u2.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void RelationalOperatorOutput(bool ordering, bool not_equal, int width, const double* mode,
                                     const double* u1, const double* u2, double* y) {
  if (ordering) {
    for (int i = 0; i < width; ++i) y[i] = mode[i];
    return;
  }
  for (int i = 0; i < width; ++i) y[i] = (not_equal ? u1[i] != u2[i] : u1[i] == u2[i]) ? 1.0 : 0.0;
}

}  // namespace blockflow::kernels
