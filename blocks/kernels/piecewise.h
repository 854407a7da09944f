// The kernel of piecewise (blocks/sources/piecewise.h), for its Calc
// method and for compiled diagrams (docs/paper_blocks.md#piecewise):
// points holds `rows` rows [t, v_0 .. v_{width-1}]; y is the last row
// whose time t has reached, ydot and yddot 0.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

// t has reached `next`: at or past it, or within 1e-12 (relative, for |t|
// > 1) of it, the tolerance of two coinciding hits (docs/semantics.md).
BLOCKFLOW_KERNEL bool PiecewiseReached(double t, double next) {
  if (t >= next) return true;
  const double scale = (t < 0 ? -t : t) > 1.0 ? (t < 0 ? -t : t) : 1.0;
  const double d = t - next;
  return (d < 0 ? -d : d) <= 1e-12 * scale;
}

// Output `port`: 0 y, 1 ydot, 2 yddot.
BLOCKFLOW_KERNEL void PiecewiseOutput(int port, int width, int rows, double t, const double* points, double* y) {
  if (port != 0) {
    for (int i = 0; i < width; ++i) y[i] = 0.0;
    return;
  }
  const int stride = width + 1;
  int row = 0;
  while (row + 1 < rows) {
    if (!PiecewiseReached(t, points[(row + 1) * stride])) break;
    ++row;
  }
  const double* v = points + row * stride + 1;
  for (int i = 0; i < width; ++i) y[i] = v[i];
}

}  // namespace blockflow::kernels
