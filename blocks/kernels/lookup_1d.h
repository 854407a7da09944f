// The kernel of lookup_1d (blocks/tables/lookup_1d.h), for its Calc method
// and for compiled diagrams. bp holds the n breakpoints (the block keeps
// them; a compiled diagram has them as a constant array), table the n
// values. Linear: the interval by binary search, its fraction clipped to
// [0, 1] unless `extrapolate`. Flat (`flat`): the cell is the channel's
// mode (docs/semantics.md, "Zero crossings and modes"); mode is read only
// then.
#pragma once

#include "blockflow/blocks/kernels/lookup_axis.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void Lookup1dOutput(int width, int n, bool flat, bool extrapolate, const double* bp, const double* table,
                           const double* mode, const double* u, double* y) {
  if (flat) {
    for (int i = 0; i < width; ++i) y[i] = table[static_cast<int>(mode[i])];
    return;
  }
  for (int i = 0; i < width; ++i) {
    const int k = LookupInterval(bp, n, u[i]);
    const double a = LookupFraction(bp, u[i], k, extrapolate);
    y[i] = table[k] + a * (table[k + 1] - table[k]);
  }
}

}  // namespace blockflow::kernels
