// The kernel of shaping_filter (blocks/quadrotor/shaping_filter.h), for
// its Calc methods and for compiled diagrams (docs/paper_blocks.md#shaping_filter):
// d' = -d / tau_s + rho q per channel.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void ShapingFilterOutput(int width, const double* d, double* y) {
  for (int i = 0; i < width; ++i) y[i] = d[i];
}

BLOCKFLOW_KERNEL void ShapingFilterDerivatives(int width, const double* tau_s, const double* rho,
                                     const double* q, const double* d, double* ddot) {
  for (int i = 0; i < width; ++i) ddot[i] = -d[i] / tau_s[i] + rho[i] * q[i];
}

}  // namespace blockflow::kernels
