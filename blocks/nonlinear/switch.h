// switch: pass u1 or u3 by a criterion on the control u2, per channel
// (Simulink's Switch).
//
//   u1 (width), u2 (width), u3 (width)  ->  y (width)
//
//   y = u1 when the criterion holds, else u3; criterion (`criterion`):
//   ge: u2 >= threshold (the default), gt: u2 > threshold, ne: u2 != 0.
//
// Direct feedthrough; inherits its sample time. One zero crossing a
// channel (u2 - threshold, or u2 for ne); the mode is the branch taken
// (docs/semantics.md, "Zero crossings and modes").
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/switch.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Switch final : public Block {
 public:
  enum class Criterion { kGe, kGt, kNe };
  Switch(std::string name, Criterion criterion, std::vector<double> threshold, int width,
         bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  bool Holds(double u2, double threshold) const;

  Criterion criterion_;
  int width_;
  int threshold_;
};

}  // namespace blockflow
