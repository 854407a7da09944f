// logical_operator: AND, OR, NAND, NOR, XOR or NOT of its inputs, per
// channel (Simulink's Logical Operator). An input is true where it is
// nonzero; the output is the double 1 (true) or 0 (false).
//
//   u0, ..., u{N-1} (width each)  ->  y (width)
//
//   AND: all true; OR: any true; NAND, NOR: their negations; XOR: an odd
//   number true (as Simulink's); NOT: one input, its negation.
//
// Direct feedthrough; inherits its sample time. No zero crossings: a
// continuous input is zero, false, only at instants, and inputs that
// switch (relational_operator, compare_to_constant) have theirs located
// where they switch, where this block's output follows them.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/logical_operator.h.
#pragma once

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class LogicalOperator final : public Block {
 public:
  enum class Operator { kAnd, kOr, kNand, kNor, kXor, kNot };
  LogicalOperator(std::string name, Operator op, int num_inputs, int width);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  Operator op_;
  int num_inputs_;
  int width_;
};

}  // namespace blockflow
