// The kernel of demux (blocks/math/demux.h), for its Calc method and for
// compiled diagrams (docs/compiled.md): output `port` is the `width` values
// of u from `offset` on.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <algorithm>

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void DemuxOutput(int offset, int width, const double* u, double* y) {
  std::copy(u + offset, u + offset + width, y);
}

}  // namespace blockflow::kernels
