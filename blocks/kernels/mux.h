// The kernel of mux (blocks/math/mux.h), for its Calc method and for
// compiled diagrams (docs/compiled.md): one input of `width` values copied
// to its place in y; returns the place of the next. One call per input,
// since the number of inputs is the block's own.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <algorithm>

namespace blockflow::kernels {

BLOCKFLOW_KERNEL double* MuxPiece(int width, const double* u, double* y) { return std::copy(u, u + width, y); }

}  // namespace blockflow::kernels
