// sign and abs: y = sign(u) and y = |u|, per channel.
//
//   u (width)  ->  y (width)
//
// Direct feedthrough; inherit their sample time. One zero crossing per
// channel at u = 0; the mode (the sign of u, +1 or -1; 0 for sign's u = 0
// at t = 0) is held between crossings, so that abs is y = mode * u, smooth,
// in a solver's evaluations (docs/semantics.md, "Zero crossings and
// modes").
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/sign.h.
#pragma once

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class SignOrAbs final : public Block {
 public:
  enum class Function { kSign, kAbs };
  SignOrAbs(std::string name, Function function, int width, bool locate_crossings = true);

  static BlockDescriptor DescribeSign();
  static BlockDescriptor DescribeAbs();
  static std::unique_ptr<Block> MakeSign(const BlockArgs& args);
  static std::unique_ptr<Block> MakeAbs(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  Function function_;
  int width_;
};

}  // namespace blockflow
