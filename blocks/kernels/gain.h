// The kernel of gain (blocks/math/gain.h), for its Calc method and for
// compiled diagrams (docs/compiled.md). Elementwise, k holds `rows` values
// (rows = cols = the width); as a matrix, k holds rows x cols values, row
// by row, and u has cols entries.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void GainOutput(bool matrix, int rows, int cols, const double* k, const double* u, double* y) {
  if (!matrix) {
    for (int i = 0; i < rows; ++i) y[i] = k[i] * u[i];
    return;
  }
  for (int r = 0; r < rows; ++r) {
    double acc = cols > 0 ? k[r * cols] * u[0] : 0.0;  // the first term, not 0 + it
    for (int j = 1; j < cols; ++j) acc += k[r * cols + j] * u[j];
    y[r] = acc;
  }
}

}  // namespace blockflow::kernels
