// The kernel of leso in continuous mode (blocks/quadrotor/leso.h), for its
// Calc methods and for compiled diagrams (docs/paper_blocks.md#leso). The
// states of channel i are z[3i .. 3i + 2]; omega_o and b have width values.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

// z, the state, into out (3 * width values).
BLOCKFLOW_KERNEL void LesoEstimate(int width, const double* z, double* out) {
  for (int i = 0; i < 3 * width; ++i) out[i] = z[i];
}

BLOCKFLOW_KERNEL void LesoDerivatives(int width, const double* omega_o, const double* b, const double* y,
                            const double* u, const double* z, double* zdot) {
  for (int i = 0; i < width; ++i) {
    const double w = omega_o[i];
    const double e = y[i] - z[3 * i];
    zdot[3 * i] = z[3 * i + 1] + 3.0 * w * e;
    zdot[3 * i + 1] = z[3 * i + 2] + 3.0 * w * w * e + b[i] * u[i];
    zdot[3 * i + 2] = w * w * w * e;
  }
}

}  // namespace blockflow::kernels
