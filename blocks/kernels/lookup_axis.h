// What the kernels of the lookup tables share (blocks/kernels/lookup_1d.h,
// lookup_2d.h): where an input lies on an axis of breakpoints.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <algorithm>

namespace blockflow::kernels {

// The interval of u on an axis of n breakpoints, in [0, n - 2]: the first
// breakpoint above u, less one.
BLOCKFLOW_KERNEL int LookupInterval(const double* bp, int n, double u) {
  const double* above = std::upper_bound(bp, bp + n, u);
  const int i = static_cast<int>(above - bp) - 1;
  return std::clamp(i, 0, n - 2);
}

// Where u lies in interval i, clipped to [0, 1] unless `extrapolate`.
BLOCKFLOW_KERNEL double LookupFraction(const double* bp, double u, int i, bool extrapolate) {
  const double a = (u - bp[i]) / (bp[i + 1] - bp[i]);
  return extrapolate ? a : std::clamp(a, 0.0, 1.0);
}

}  // namespace blockflow::kernels
