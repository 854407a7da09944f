// The interpreter's batched calls (docs/compiled.md#the-interpreter).
//
// A solver evaluation calls, for each block, its outputs and derivatives.
// Through the virtual Calc methods each call loads the block, its view of
// the context and its kernel's widths from wherever they live. A block may
// instead give the interpreter a plain function (an RhsBatchFn) and the
// numbers it needs (an RhsItem, resolved when the run is built): the
// interpreter then calls the function once for each run of blocks, next to
// one another in the schedule, that share it, and the function walks
// their items, which lie side by side in one array.
#pragma once

namespace blockflow {

// One block's calls of a solver evaluation, as numbers and pointers fixed
// for the run. The interpreter fills u, in, p, y and x; the block fills k,
// a and b (RhsBatch).
struct RhsItem {
  const double* u;            // input 0 (nullptr for a block without inputs)
  const double* const* in;    // every input, by port
  const double* const* p;     // every parameter, by index
  // Output 0 (nullptr for a block without outputs). A block's outputs lie
  // one after another in port order: output q at y + the widths of the
  // outputs before it.
  double* y;
  const double* k;            // the block's choice: its run constants, a parameter
  int x;                      // the offset of its continuous states in x and xdot
  int a, b;                   // the block's choice: a width, an order
};

// Makes the calls of n items, one after another in order: item i's
// outputs, then its derivatives into xdot + x, read from x + x at time t,
// as the block's CalcOutput and CalcDerivatives would, bit for bit. It
// must not throw: arithmetic only.
using RhsBatchFn = void (*)(const RhsItem* items, int n, double t, const double* x, double* xdot) noexcept;

// What a block returns from Block::RhsBatchFor: fn, or nullptr when the
// calls have no batched form, and its part of the item.
struct RhsBatch {
  RhsBatchFn fn = nullptr;
  const double* k = nullptr;
  int a = 0, b = 0;
};

}  // namespace blockflow
