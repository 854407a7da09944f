// One axis of a lookup table (lookup_1d has one, lookup_2d two): its
// strictly increasing breakpoints, the search for the interval or the cell
// an input falls in, and the zero crossings at the edges of a flat table's
// cells. Shared by blocks/tables/lookup_1d and lookup_2d.
//
// With n breakpoints bp[0] < ... < bp[n-1]:
//
// - linear: the interval i in [0, n-2] with bp[i] <= u < bp[i+1] (the
//   first or the last one outside the breakpoints), and the fraction
//   a = (u - bp[i]) / (bp[i+1] - bp[i]), clipped to [0, 1] unless the
//   table extrapolates;
// - nearest, below, above: the cell k in [0, n-1] whose breakpoint gives
//   the value. Cell k lies between the edges e[k-1] and e[k] (n - 1 edges;
//   the first and the last cell reach to -inf and +inf, a clip):
//     nearest  e[j] = (bp[j] + bp[j+1]) / 2, cell [e[k-1], e[k])  (ties go up)
//     below    e[j] = bp[j+1],               cell [e[k-1], e[k])  (bp[k] <= u)
//     above    e[j] = bp[j],                 cell (e[k-1], e[k]]  (u <= bp[k])
//
// The search is a binary search over the breakpoints (or the edges),
// O(log n), and allocates nothing.
#pragma once

#include <string>
#include <vector>

#include "blockflow/engine/param_spec.h"

namespace blockflow {

enum class Interpolation { kLinear, kNearest, kBelow, kAbove };
enum class Extrapolation { kClip, kLinear };

// The parameters both tables take, spelt once.
const ParamSpec& InterpolationParam();
const ParamSpec& ExtrapolationParam();
Interpolation InterpolationNamed(const std::string& name);
Extrapolation ExtrapolationNamed(const std::string& name);

// "" when `breakpoints` are at least 2, finite and strictly increasing;
// else what is wrong, naming the index: "must increase strictly:
// breakpoints[2] = 1 is not above breakpoints[1] = 1".
std::string BreakpointsProblem(const std::vector<double>& breakpoints, const std::string& name);

class LookupAxis {
 public:
  // `breakpoints` passed BreakpointsProblem.
  LookupAxis(std::vector<double> breakpoints, Interpolation interpolation);

  int size() const { return static_cast<int>(breakpoints_.size()); }
  double breakpoint(int k) const { return breakpoints_[k]; }

  // The breakpoints, for the tables' kernels (linear interpolation: the
  // interval and its fraction; blocks/kernels/lookup_1d.h, lookup_2d.h).
  const double* breakpoints() const { return breakpoints_.data(); }
  // Their values as a C++ array's initializer, "{(0x1p+0), ...}", for a
  // compiled diagram (docs/compiled.md): exact, written by BlockCode::Real.
  std::string ArrayInitializer() const;

  // Flat tables: the cell of u, in [0, size() - 1].
  int Cell(double u) const;
  // The two zero-crossing functions of cell k at u: g[0] = u - e[k] (rising:
  // u left the cell upwards), g[1] = u - e[k-1] (falling: downwards); an
  // edge the cell does not have reads -1 and +1, which never cross.
  void CellCrossings(double u, int cell, double* g) const;
  // The cell after crossings (+1 rising, -1 falling, 0 none) of those two
  // functions: at least one cell on, and as far as u's own cell when u
  // jumped across several.
  int CellAfterCrossing(double u, int cell, int up_crossed, int down_crossed) const;

 private:
  std::vector<double> breakpoints_;
  std::vector<double> edges_;  // flat cells' edges, size() - 1 of them
  bool ties_go_down_;          // above: u on an edge is in the lower cell
};

}  // namespace blockflow
