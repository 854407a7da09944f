// The kernel of constant (blocks/sources/constant.h), for its Calc method
// and for compiled diagrams: y = value.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void ConstantOutput(int width, const double* value, double* y) {
  for (int i = 0; i < width; ++i) y[i] = value[i];
}

}  // namespace blockflow::kernels
