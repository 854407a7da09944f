// The kernel of switch (blocks/nonlinear/switch.h), for its Calc method and
// for compiled diagrams (docs/compiled.md): the mode of a channel is the
// branch taken (> 0: u1, else u3).
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void SwitchOutput(int width, const double* mode, const double* u1, const double* u3, double* y) {
  for (int i = 0; i < width; ++i) y[i] = mode[i] > 0.0 ? u1[i] : u3[i];
}

}  // namespace blockflow::kernels
