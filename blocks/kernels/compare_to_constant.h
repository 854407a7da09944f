// The kernel of compare_to_constant (blocks/math/compare_to_constant.h),
// for its Calc method and for compiled diagrams (docs/compiled.md): an
// ordering (<, <=, >, >=) passes its held result, the mode; == and ~=
// (not_equal) compare u with the constant.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void CompareToConstantOutput(bool ordering, bool not_equal, int width, const double* constant,
                                    const double* mode, const double* u, double* y) {
  if (ordering) {
    for (int i = 0; i < width; ++i) y[i] = mode[i];
    return;
  }
  for (int i = 0; i < width; ++i) y[i] = (not_equal ? u[i] != constant[i] : u[i] == constant[i]) ? 1.0 : 0.0;
}

}  // namespace blockflow::kernels
