// The kernel of product (blocks/math/product.h), for its Calc method and
// for compiled diagrams (docs/compiled.md): y starts at 1, then each input
// multiplies or divides it, in the order of the inputs. One call per input,
// since the number of inputs is the block's own.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void ProductClear(int width, double* y) {
  for (int i = 0; i < width; ++i) y[i] = 1.0;
}

BLOCKFLOW_KERNEL void ProductApply(int width, bool divide, const double* u, double* y) {
  if (divide) {
    for (int i = 0; i < width; ++i) y[i] /= u[i];
  } else {
    for (int i = 0; i < width; ++i) y[i] *= u[i];
  }
}

}  // namespace blockflow::kernels
