// The kernel of itae (blocks/quadrotor/itae.h), for its Calc methods and
// for compiled diagrams (docs/paper_blocks.md#itae). x holds
// integral(t |e_i|) for every channel, then integral(u_i^2); w1 and w2
// point at one value each.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <cmath>

namespace blockflow::kernels {

// Output `port`: 0 J (1 value), 1 per_channel (width).
BLOCKFLOW_KERNEL void ItaeOutput(int port, int width, const double* w1_value, const double* w2_value,
                       const double* x, double* y) {
  const double w1 = w1_value[0], w2 = w2_value[0];
  double total = 0.0;
  for (int i = 0; i < width; ++i) {
    const double share = w1 * x[i] + w2 * x[width + i];
    if (port == 1) y[i] = share;
    total += share;
  }
  if (port == 0) y[0] = total;
}

BLOCKFLOW_KERNEL void ItaeDerivatives(int width, double t, const double* e, const double* u, double* xdot) {
  for (int i = 0; i < width; ++i) {
    xdot[i] = t * std::fabs(e[i]);
    xdot[width + i] = u[i] * u[i];
  }
}

}  // namespace blockflow::kernels
