// dead_zone: zero output inside [start, end], per channel.
//
//   u (width)  ->  y (width)
//
//   y = u - start  if u < start
//   y = 0          if start <= u <= end
//   y = u - end    if u > end
//
// Direct feedthrough; inherits its sample time. Zero crossings at u = start
// and u = end; a mode per channel (-1 below, 0 inside, +1 above) holds the
// branch between them (docs/semantics.md, "Zero crossings and modes").
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/dead_zone.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class DeadZone final : public Block {
 public:
  DeadZone(std::string name, std::vector<double> start, std::vector<double> end, int width,
           bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  int width_;
  int start_, end_;
};

// The mode of a signal between two thresholds after crossings of
// (u - low, u - high): -1 below, 0 between, +1 above; a jump across both
// ends beyond the one crossed last. Shared by dead_zone and saturation.
double BandMode(double mode, int low_crossed, int high_crossed);

}  // namespace blockflow
