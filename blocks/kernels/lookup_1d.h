// The kernel of lookup_1d (blocks/tables/lookup_1d.h), for its Calc method
// and for compiled diagrams. bp holds the n breakpoints (the block keeps
// them; a compiled diagram has them as a constant array), table the n
// values. Linear: the interval by binary search, its fraction clipped to
// [0, 1] unless `extrapolate`. Flat (`flat`): the cell is the channel's
// mode (docs/semantics.md, "Zero crossings and modes"); mode is read only
// then.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <algorithm>

namespace blockflow::kernels {

// The interval of u, in [0, n - 2]: the first breakpoint above u, less one.
BLOCKFLOW_KERNEL int Lookup1dInterval(const double* bp, int n, double u) {
  const double* above = std::upper_bound(bp, bp + n, u);
  const int i = static_cast<int>(above - bp) - 1;
  return std::clamp(i, 0, n - 2);
}

BLOCKFLOW_KERNEL double Lookup1dFraction(const double* bp, double u, int i, bool extrapolate) {
  const double a = (u - bp[i]) / (bp[i + 1] - bp[i]);
  return extrapolate ? a : std::clamp(a, 0.0, 1.0);
}

BLOCKFLOW_KERNEL void Lookup1dOutput(int width, int n, bool flat, bool extrapolate, const double* bp, const double* table,
                           const double* mode, const double* u, double* y) {
  if (flat) {
    for (int i = 0; i < width; ++i) y[i] = table[static_cast<int>(mode[i])];
    return;
  }
  for (int i = 0; i < width; ++i) {
    const int k = Lookup1dInterval(bp, n, u[i]);
    const double a = Lookup1dFraction(bp, u[i], k, extrapolate);
    y[i] = table[k] + a * (table[k + 1] - table[k]);
  }
}

}  // namespace blockflow::kernels
