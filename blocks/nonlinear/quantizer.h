// quantizer: rounds a signal to a multiple of an interval, per channel
// (Simulink's Quantizer).
//
//   u (width)  ->  y (width)
//
//   y = q round(u / q)      (round: half away from zero), q > 0
//
// Direct feedthrough; inherits its sample time. Zero crossings at the
// steps' edges: the mode of a channel is its level n (y = q n), and its
// two functions u - q (n + 1/2) (rising) and u - q (n - 1/2) (falling)
// move it one level up or down (docs/semantics.md, "Zero crossings and
// modes").
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/quantizer.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Quantizer final : public Block {
 public:
  // `interval` has 1 or `width` values, each > 0.
  Quantizer(std::string name, std::vector<double> interval, int width, bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  int width_;
  int interval_;
};

// The level after crossings of (x - (level + 1/2), x - (level - 1/2)),
// where `nearest` is round(x): at least one level up after a rising
// crossing, one down after a falling one, and as far as `nearest` when x
// jumped across several. Shared by quantizer and multiport_switch.
double LevelAfterCrossing(double level, double nearest, int up_crossed, int down_crossed);

}  // namespace blockflow
