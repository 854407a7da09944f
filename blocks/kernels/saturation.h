// The kernel of saturation (blocks/nonlinear/saturation.h), for its Calc
// method and for compiled diagrams (docs/compiled.md): the branch is the
// mode of the channel (-1 at lower, 0 linear, +1 at upper).
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void SaturationOutput(int width, const double* lower, const double* upper, const double* mode,
                             const double* u, double* y) {
  for (int i = 0; i < width; ++i) y[i] = mode[i] > 0.0 ? upper[i] : mode[i] < 0.0 ? lower[i] : u[i];
}

}  // namespace blockflow::kernels
