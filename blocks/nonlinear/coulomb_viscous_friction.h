// coulomb_viscous_friction: Coulomb (offset) plus viscous (gain)
// friction, per channel (Simulink's Coulomb and Viscous Friction).
//
//   u (width)  ->  y (width)
//
//   y = sign(u) (gain |u| + offset)  =  gain u + offset sign(u)
//
// so y(0) = 0 and y jumps by 2 offset as u passes zero. Direct
// feedthrough; inherits its sample time. One zero crossing a channel at
// u = 0; the mode is sign(u), held between crossings (docs/semantics.md,
// "Zero crossings and modes"), so that in a solver's evaluations y stays
// gain u + offset mode until the crossing is located.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/coulomb_viscous_friction.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class CoulombViscousFriction final : public Block {
 public:
  // `offset` and `gain` have 1 or `width` values, each >= 0.
  CoulombViscousFriction(std::string name, std::vector<double> offset, std::vector<double> gain,
                         int width, bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  int width_;
  int offset_, gain_;
};

}  // namespace blockflow
