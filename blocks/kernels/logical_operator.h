// The kernel of logical_operator (blocks/math/logical_operator.h), for its
// Calc method and for compiled diagrams (docs/compiled.md). y first counts
// the true (nonzero) inputs of each channel, one call per input (the
// number of inputs is the block's own), then becomes the result, 1 or 0;
// operators numbered as LogicalOperator::Operator.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

namespace logical_operator {
enum : int { kAnd, kOr, kNand, kNor, kXor, kNot };
}  // namespace logical_operator

BLOCKFLOW_KERNEL void LogicalOperatorClear(int width, double* y) {
  for (int i = 0; i < width; ++i) y[i] = 0.0;
}

BLOCKFLOW_KERNEL void LogicalOperatorCount(int width, const double* u, double* y) {
  for (int i = 0; i < width; ++i) y[i] += u[i] != 0.0 ? 1.0 : 0.0;
}

BLOCKFLOW_KERNEL void LogicalOperatorResult(int op, int num_inputs, int width, double* y) {
  namespace o = logical_operator;
  for (int i = 0; i < width; ++i) {
    const int true_count = static_cast<int>(y[i]);
    bool result = false;
    switch (op) {
      case o::kAnd: result = true_count == num_inputs; break;
      case o::kOr: result = true_count > 0; break;
      case o::kNand: result = true_count != num_inputs; break;
      case o::kNor: result = true_count == 0; break;
      case o::kXor: result = true_count % 2 == 1; break;
      case o::kNot: result = true_count == 0; break;
    }
    y[i] = result ? 1.0 : 0.0;
  }
}

}  // namespace blockflow::kernels
