// demux: splits one vector into consecutive pieces.
//
//   u (sum(widths))  ->  y0 (widths[0]), y1 (widths[1]), ...
//
//   y_i = u[o_i .. o_i + widths[i] - 1],   o_i = widths[0] + ... + widths[i-1]
//
// Every output feeds through from u; inherits its sample time.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/demux.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Demux final : public Block {
 public:
  // One output per entry of `widths` (each >= 1).
  Demux(std::string name, std::vector<int> widths);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  std::vector<int> widths_;
  std::vector<int> offsets_;  // where output i starts in u
};

}  // namespace blockflow
