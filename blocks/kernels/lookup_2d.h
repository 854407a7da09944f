// The kernel of lookup_2d (blocks/tables/lookup_2d.h), for its Calc method
// and for compiled diagrams. rows (m values) and cols (n) are the
// breakpoints of u0 and u1 (the block keeps them; a compiled diagram has
// them as constant arrays), table is row-major m x n. Linear: bilinear,
// each axis's interval by binary search and its fraction clipped to [0, 1]
// unless `extrapolate`. Flat (`flat`): the cells are the channel's two
// modes (docs/semantics.md, "Zero crossings and modes"); mode is read only
// then.
#pragma once

#include "blockflow/blocks/kernels/lookup_axis.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void Lookup2dOutput(int width, int m, int n, bool flat, bool extrapolate, const double* rows,
                           const double* cols, const double* t, const double* mode, const double* u0,
                           const double* u1, double* y) {
  if (flat) {
    for (int i = 0; i < width; ++i)
      y[i] = t[static_cast<int>(mode[2 * i]) * n + static_cast<int>(mode[2 * i + 1])];
    return;
  }
  for (int ch = 0; ch < width; ++ch) {
    const int i = LookupInterval(rows, m, u0[ch]);
    const int j = LookupInterval(cols, n, u1[ch]);
    const double a = LookupFraction(rows, u0[ch], i, extrapolate);
    const double b = LookupFraction(cols, u1[ch], j, extrapolate);
    const double* lo = t + i * n + j;  // T[i][j], T[i][j+1]
    const double* hi = lo + n;         // T[i+1][j], T[i+1][j+1]
    y[ch] = (1 - a) * (1 - b) * lo[0] + a * (1 - b) * hi[0] + (1 - a) * b * lo[1] + a * b * hi[1];
  }
}

}  // namespace blockflow::kernels
