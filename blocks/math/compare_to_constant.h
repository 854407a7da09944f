// compare_to_constant: y = 1 where u op constant holds, else 0, per
// channel (Simulink's Compare To Constant), with op one of ==, ~=, <, <=,
// >, >= and `constant` one value or one per channel.
//
//   u (width)  ->  y (width), 0 or 1
//
// Direct feedthrough; inherits its sample time. For <, <=, > and >= one
// zero crossing a channel at u - constant = 0; the mode is the result,
// held between crossings (docs/semantics.md, "Zero crossings and modes").
// == and ~= have none and are computed from the input.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/compare_to_constant.h.
#pragma once

#include <vector>

#include "blockflow/blocks/math/relation.h"
#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class CompareToConstant final : public Block {
 public:
  CompareToConstant(std::string name, Relation relation, std::vector<double> constant, int width,
                    bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  Relation relation_;
  int width_;
  int constant_;
};

}  // namespace blockflow
