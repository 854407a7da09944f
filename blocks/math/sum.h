// sum: y = s0 u0 + s1 u1 + ..., with the signs written as text ("+-").
//
//   u0, u1, ... (width each, one per sign)  ->  y (width)
//
// Direct feedthrough from every input; inherits its sample time. A '|' in
// the signs is ignored (as in Simulink's "|+-").
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/sum.h.
#pragma once

#include <string>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Sum final : public Block {
 public:
  Sum(std::string name, const std::string& signs, int width);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  RhsBatch RhsBatchFor(const BlockContext& c, const int* ports, int n, bool derivatives) const override;

 private:
  std::vector<double> signs_;
  int width_;
};

}  // namespace blockflow
