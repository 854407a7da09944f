// The kernel of dot_product (blocks/math/dot_product.h), for its Calc
// method and for compiled diagrams (docs/compiled.md).
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void DotProductOutput(int width, const double* u1, const double* u2, double* y) {
  double sum = 0.0;
  for (int i = 0; i < width; ++i) sum += u1[i] * u2[i];
  y[0] = sum;
}

}  // namespace blockflow::kernels
