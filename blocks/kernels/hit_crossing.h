// The kernel of hit_crossing (blocks/nonlinear/hit_crossing.h), for its
// Calc method and for compiled diagrams (docs/compiled.md). The modes of
// channel i: mode[2 i] the count of crossings, mode[2 i + 1] the time of
// the last; y is 1 at that time, count the count.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void HitCrossingOutput(bool count, int width, const double* mode, double t, double* y) {
  for (int i = 0; i < width; ++i)
    y[i] = count ? mode[2 * i] : (mode[2 * i] > 0.0 && mode[2 * i + 1] == t ? 1.0 : 0.0);
}

}  // namespace blockflow::kernels
