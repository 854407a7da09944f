// lookup_1d: a one-dimensional lookup table, elementwise over its input
// (Simulink's 1-D Lookup Table).
//
//   u (width)  ->  y (width)
//
// With breakpoints bp[0] < ... < bp[n-1] and table values T[0..n-1]
// (T[k] is the value at bp[k]), per channel:
//
//   linear    y = T[i] + a (T[i+1] - T[i]),  a = (u - bp[i]) / (bp[i+1] - bp[i]),
//             bp[i] <= u < bp[i+1]; beyond the ends a is clipped to [0, 1]
//             (extrapolation: clip, y = T[0] or T[n-1]) or not (linear: the
//             end interval's line)
//   nearest   y = T[k], bp[k] the nearest breakpoint (halfway: the upper)
//   below     y = T[k], bp[k] the last breakpoint <= u   (T[0] below bp[0])
//   above     y = T[k], bp[k] the first breakpoint >= u  (T[n-1] above bp[n-1])
//
// The flat tables clip beyond the ends (extrapolation: linear is refused
// for them). Direct feedthrough; inherits its sample time. The interval is
// found by binary search (blocks/tables/lookup_axis.h).
//
// Zero crossings: a flat table jumps at the edges of its cells; its mode
// per channel is the cell k (y = T[k]), and two functions per channel,
// u - (upper edge) rising and u - (lower edge) falling, move it (as
// quantizer's levels; docs/semantics.md, "Zero crossings and modes").
// linear is continuous and declares none: its slope jumps at the
// breakpoints, which the solver meets as a kink, as in Simulink, where the
// 1-D Lookup Table declares no zero crossings either.
//
// The breakpoints are kept in the block (a study cannot change them: they
// must stay increasing); the table is a context parameter, so that a sweep
// or a tune may vary table[k]. The kernel of y is blocks/kernels/lookup_1d.h
// (a compiled diagram holds the breakpoints as a constant array).
#pragma once

#include <vector>

#include "blockflow/blocks/tables/lookup_axis.h"
#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Lookup1d final : public Block {
 public:
  // `breakpoints` at least 2, finite, strictly increasing; `table` one
  // finite value per breakpoint; extrapolation kLinear only with kLinear
  // interpolation.
  Lookup1d(std::string name, std::vector<double> breakpoints, std::vector<double> table,
           Interpolation interpolation, Extrapolation extrapolation, int width,
           bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  // The axis of `breakpoints`, refused (ParameterError) unless checked.
  LookupAxis CheckedAxis(std::vector<double> breakpoints, Interpolation interpolation) const;

  LookupAxis axis_;
  bool flat_;
  bool extrapolate_;
  int width_;
  int table_;
};

}  // namespace blockflow
