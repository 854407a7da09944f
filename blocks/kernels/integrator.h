// The kernel of integrator (blocks/continuous/integrator.h), for its Calc
// methods and for compiled diagrams: y = clamp(x, lower, upper); x' = u,
// or 0 in a channel whose mode holds it at a limit (docs/semantics.md,
// "Zero crossings and modes"). Without a finite limit (`limited` false)
// the modes are not read and may be null.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <algorithm>

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void IntegratorOutput(int width, const double* lower, const double* upper, const double* x,
                             double* y) {
  for (int i = 0; i < width; ++i) y[i] = std::clamp(x[i], lower[i], upper[i]);
}

BLOCKFLOW_KERNEL void IntegratorDerivatives(int width, bool limited, const double* u, const double* mode,
                                  double* xdot) {
  if (!limited) {
    for (int i = 0; i < width; ++i) xdot[i] = u[i];
    return;
  }
  for (int i = 0; i < width; ++i) xdot[i] = mode[i] != 0.0 ? 0.0 : u[i];
}

}  // namespace blockflow::kernels
