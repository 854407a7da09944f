// The kernel of transfer_function (blocks/continuous/transfer_function.h),
// for its Calc methods and for compiled diagrams (docs/compiled.md). Run
// constants k: k[0] = b_0, k[i] = b_i - b_0 a_i and k[n + i] = a_i for
// i = 1..n; the states of channel ch are x[ch * n .. ch * n + n - 1].
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void TransferFunctionOutput(int order, int width, bool feedthrough, const double* k,
                                   const double* u, const double* x, double* y) {
  for (int ch = 0; ch < width; ++ch) {
    const double* xc = x + ch * order;
    // The sum starts with its first term (not 0 + it, which costs an
    // addition that a compiler may not drop: 0 + -0 is +0).
    double acc = feedthrough ? k[0] * u[ch] : order > 0 ? k[1] * xc[order - 1] : 0.0;
    for (int i = feedthrough ? 1 : 2; i <= order; ++i) acc += k[i] * xc[order - i];
    y[ch] = acc;
  }
}

BLOCKFLOW_KERNEL void TransferFunctionDerivatives(int order, int width, const double* k, const double* u,
                                        const double* x, double* xdot) {
  const double* a = k + order;
  for (int ch = 0; ch < width; ++ch) {
    const double* xc = x + ch * order;
    double* dx = xdot + ch * order;
    for (int i = 0; i + 1 < order; ++i) dx[i] = xc[i + 1];
    double top = u[ch];
    for (int i = 1; i <= order; ++i) top -= a[i] * xc[order - i];
    dx[order - 1] = top;
  }
}

}  // namespace blockflow::kernels
