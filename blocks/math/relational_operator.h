// relational_operator: y = 1 where u1 op u2 holds, else 0, per channel
// (Simulink's Relational Operator), with op one of ==, ~=, <, <=, >, >=.
//
//   u1 (width), u2 (width)  ->  y (width), 0 or 1
//
// Direct feedthrough; inherits its sample time. For <, <=, > and >= one
// zero crossing a channel at u1 - u2 = 0; the mode is the result, held
// between crossings (docs/semantics.md, "Zero crossings and modes"). ==
// and ~= have none: with continuous inputs they change only at instants,
// and they are computed from the inputs.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/relational_operator.h.
#pragma once

#include "blockflow/blocks/math/relation.h"
#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class RelationalOperator final : public Block {
 public:
  RelationalOperator(std::string name, Relation relation, int width, bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  Relation relation_;
  int width_;
};

}  // namespace blockflow
