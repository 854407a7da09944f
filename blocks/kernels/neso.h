// The kernel of neso (blocks/quadrotor/neso.h), for its Calc methods and
// for compiled diagrams (docs/paper_blocks.md#neso). The states of channel
// i are z[3i .. 3i + 2]; every parameter has width values.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <cmath>

namespace blockflow::kernels {

// Han's fal: e / delta^(1-alpha) for |e| <= delta, |e|^alpha sign(e) otherwise.
BLOCKFLOW_KERNEL double NesoFal(double e, double alpha, double delta) {
  const double magnitude = std::fabs(e);
  if (magnitude <= delta) return e / std::pow(delta, 1.0 - alpha);
  return std::copysign(std::pow(magnitude, alpha), e);
}

BLOCKFLOW_KERNEL void NesoEstimate(int width, const double* z, double* out) {
  for (int i = 0; i < 3 * width; ++i) out[i] = z[i];
}

BLOCKFLOW_KERNEL void NesoDerivatives(int width, const double* beta1, const double* beta2, const double* beta3,
                            const double* alpha1, const double* alpha2, const double* delta,
                            const double* b0, const double* y, const double* u, const double* z,
                            double* zdot) {
  for (int i = 0; i < width; ++i) {
    const double e = z[3 * i] - y[i];
    zdot[3 * i] = z[3 * i + 1] - beta1[i] * e;
    zdot[3 * i + 1] = z[3 * i + 2] - beta2[i] * NesoFal(e, alpha1[i], delta[i]) + b0[i] * u[i];
    zdot[3 * i + 2] = -beta3[i] * NesoFal(e, alpha2[i], delta[i]);
  }
}

}  // namespace blockflow::kernels
