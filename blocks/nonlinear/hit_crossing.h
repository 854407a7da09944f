// hit_crossing: detects u crossing an offset, per channel (Simulink's Hit
// Crossing), and makes the solver stop exactly there.
//
//   u (width)  ->  y (width), count (width)
//
// y is 1 at the instant of a crossing (in the direction asked: rising,
// falling or either) and 0 otherwise; count is the number of crossings so
// far. Every crossing is an event of the run (`blockflow run --events`).
// Modes a channel: the count and the time of the last crossing.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/hit_crossing.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class HitCrossing final : public Block {
 public:
  HitCrossing(std::string name, std::vector<double> offset, int direction, int width,
              bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  int width_;
  int offset_;
};

}  // namespace blockflow
