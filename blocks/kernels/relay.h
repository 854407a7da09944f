// The kernel of relay (blocks/nonlinear/relay.h), for its Calc method and
// for compiled diagrams (docs/compiled.md): the mode of a channel is its
// on (> 0) or off state.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void RelayOutput(int width, const double* on_value, const double* off_value, const double* mode,
                        double* y) {
  for (int i = 0; i < width; ++i) y[i] = mode[i] > 0.0 ? on_value[i] : off_value[i];
}

}  // namespace blockflow::kernels
