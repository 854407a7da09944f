// What every kernel header of blocks/kernels/ includes (docs/compiled.md).
//
// A kernel is the arithmetic of a block's Calc method as a function on
// plain pointers, in a header that includes only the standard library,
// this file and other kernels: the block's Calc method calls it, and the
// code generator copies the header's text into a compiled diagram's
// source, where the call is made with the diagram's widths and offsets as
// literals. The compiler must inline it there, to fold those literals into
// straight-line code; its heuristics do not for a kernel with loops called
// a hundred times in one function, so a kernel is declared
// BLOCKFLOW_KERNEL.
#pragma once

#define BLOCKFLOW_KERNEL inline __attribute__((always_inline))
