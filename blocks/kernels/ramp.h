// The kernel of ramp (blocks/sources/ramp.h), for its Calc method and for
// compiled diagrams: y = initial_output + slope (t - start_time) once t
// is past start_time.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void RampOutput(int width, double t, const double* slope, const double* start,
                       const double* initial, double* y) {
  for (int i = 0; i < width; ++i)
    y[i] = initial[i] + (t > start[i] ? slope[i] * (t - start[i]) : 0.0);
}

}  // namespace blockflow::kernels
