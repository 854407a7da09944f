// The kernel of sign and abs (blocks/nonlinear/sign.h), for their Calc
// method and for compiled diagrams (docs/compiled.md): the mode of a
// channel is the held sign of u.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void SignOrAbsOutput(bool sign, int width, const double* mode, const double* u, double* y) {
  for (int i = 0; i < width; ++i) y[i] = sign ? mode[i] : (mode[i] < 0.0 ? -u[i] : u[i]);
}

}  // namespace blockflow::kernels
