// The kernel of dead_zone (blocks/nonlinear/dead_zone.h), for its Calc
// method and for compiled diagrams (docs/compiled.md): the branch is the
// mode of the channel (-1 below, 0 inside, +1 above).
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void DeadZoneOutput(int width, const double* start, const double* end, const double* mode,
                           const double* u, double* y) {
  for (int i = 0; i < width; ++i) y[i] = mode[i] > 0.0 ? u[i] - end[i] : mode[i] < 0.0 ? u[i] - start[i] : 0.0;
}

}  // namespace blockflow::kernels
