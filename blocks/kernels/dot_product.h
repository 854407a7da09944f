// The kernel of dot_product (blocks/math/dot_product.h), for its Calc
// method and for compiled diagrams (docs/compiled.md).
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void DotProductOutput(int width, const double* u1, const double* u2, double* y) {
  double sum = width > 0 ? u1[0] * u2[0] : 0.0;  // the first term, not 0 + it
  for (int i = 1; i < width; ++i) sum += u1[i] * u2[i];
  y[0] = sum;
}

}  // namespace blockflow::kernels
