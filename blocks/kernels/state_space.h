// The kernel of state_space (blocks/continuous/state_space.h), for its
// Calc methods and for compiled diagrams: y = C x + D u, x' = A x + B u,
// with the matrices row-major (A n x n, B n x m, C p x n, D p x m).
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

// out = M v (+ out when `accumulate`), M row-major rows x cols.
BLOCKFLOW_KERNEL void StateSpaceMultiply(const double* m, int rows, int cols, const double* v, double* out,
                               bool accumulate) {
  for (int r = 0; r < rows; ++r) {
    // Not 0 + the first term, an addition a compiler may not drop.
    double acc = accumulate ? out[r] : 0.0;
    if (cols > 0) acc = accumulate ? acc + m[r * cols] * v[0] : m[r * cols] * v[0];
    for (int j = 1; j < cols; ++j) acc += m[r * cols + j] * v[j];
    out[r] = acc;
  }
}

// d is null when D is zero (no feedthrough).
BLOCKFLOW_KERNEL void StateSpaceOutput(int n, int m, int p, const double* c, const double* d, const double* x,
                             const double* u, double* y) {
  StateSpaceMultiply(c, p, n, x, y, false);
  if (d) StateSpaceMultiply(d, p, m, u, y, true);
}

BLOCKFLOW_KERNEL void StateSpaceDerivatives(int n, int m, const double* a, const double* b, const double* x,
                                  const double* u, double* xdot) {
  StateSpaceMultiply(a, n, n, x, xdot, false);
  StateSpaceMultiply(b, n, m, u, xdot, true);
}

}  // namespace blockflow::kernels
