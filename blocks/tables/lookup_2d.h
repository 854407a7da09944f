// lookup_2d: a two-dimensional lookup table, elementwise over its inputs
// (Simulink's 2-D Lookup Table).
//
//   u0 (width), u1 (width)  ->  y (width)
//
// u0 selects the row, u1 the column: with row breakpoints r[0] < ... <
// r[m-1] (for u0), column breakpoints c[0] < ... < c[n-1] (for u1) and a
// table T of m rows and n columns (T[i][j] is the value at (r[i], c[j])),
// per channel:
//
//   linear    bilinear: with i, a the interval and fraction of u0 on the
//             rows and j, b those of u1 on the columns (as lookup_1d's),
//             y = (1-a)(1-b) T[i][j] + a (1-b) T[i+1][j]
//               + (1-a) b T[i][j+1] + a b T[i+1][j+1]
//             (a, b clipped to [0, 1] beyond the ends, or not with
//             extrapolation: linear)
//   nearest, below, above
//             y = T[k][l], k the cell of u0 on the rows and l that of u1
//             on the columns, as lookup_1d's
//
// The same interpolation and extrapolation hold on both axes. Direct
// feedthrough; inherits its sample time; binary search on each axis
// (blocks/tables/lookup_axis.h).
//
// Zero crossings: a flat table has two modes per channel (the row cell k
// and the column cell l) and four functions: u0 - (upper, lower row edge)
// and u1 - (upper, lower column edge). linear declares none (continuous,
// its slope jumps on the breakpoint lines), as lookup_1d.
//
// The breakpoints are kept in the block; the table (row-major) is a context
// parameter, which a sweep may vary (table[i*n + j]). The kernel of y is
// blocks/kernels/lookup_2d.h (a compiled diagram holds the breakpoints as
// constant arrays).
#pragma once

#include <vector>

#include "blockflow/blocks/tables/lookup_axis.h"
#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Lookup2d final : public Block {
 public:
  // Each axis at least 2 finite, strictly increasing breakpoints; `table`
  // row-major, rows = row_breakpoints.size(), cols = column_breakpoints.size(),
  // every value finite (`rows` and `cols` as given, checked against them).
  Lookup2d(std::string name, std::vector<double> row_breakpoints,
           std::vector<double> column_breakpoints, std::vector<double> table, int rows, int cols,
           Interpolation interpolation, Extrapolation extrapolation, int width,
           bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  LookupAxis CheckedAxis(const ParamSpec& spec, std::vector<double> breakpoints,
                         Interpolation interpolation) const;

  LookupAxis rows_;
  LookupAxis cols_;
  bool flat_;
  bool extrapolate_;
  int width_;
  int table_;
};

}  // namespace blockflow
