// The kernel of clock (blocks/sources/clock.h), for its Calc method and
// for compiled diagrams: y = t.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void ClockOutput(double t, double* y) { y[0] = t; }

}  // namespace blockflow::kernels
