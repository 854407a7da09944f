// The kernel of multiport_switch (blocks/nonlinear/multiport_switch.h),
// for its Calc method and for compiled diagrams (docs/compiled.md). The
// mode is the level n; `base` the level that selects u0. The index is
// clipped to the data inputs (an out-of-range level is refused, when
// asked, where the modes change). One call per data input (their number
// is the block's own): the selected one copies itself to y.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <algorithm>

namespace blockflow::kernels {

BLOCKFLOW_KERNEL int MultiportSwitchIndex(double level, int base, int num_inputs) {
  return static_cast<int>(std::clamp(level - base, 0.0, static_cast<double>(num_inputs - 1)));
}

BLOCKFLOW_KERNEL void MultiportSwitchPick(int input, int base, int num_inputs, int width, const double* mode,
                                const double* u, double* y) {
  if (MultiportSwitchIndex(mode[0], base, num_inputs) == input) std::copy(u, u + width, y);
}

}  // namespace blockflow::kernels
