// mux: concatenates its inputs into one vector.
//
//   u0 (widths[0]), u1 (widths[1]), ...  ->  y (sum(widths))
//
//   y = [u0; u1; ...]
//
// Direct feedthrough from every input; inherits its sample time.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/mux.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Mux final : public Block {
 public:
  // One input per entry of `widths` (each >= 1).
  Mux(std::string name, std::vector<int> widths);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  std::vector<int> widths_;
};

// The entries of a `widths` parameter (mux, demux) as integers in
// [1, kMaxPortWidth]; fails at the parameter otherwise.
std::vector<int> PortWidths(const BlockArgs& args, const std::string& name);

// The width of the concatenated port (mux y, demux u), the sum of the
// widths; throws std::invalid_argument when it exceeds kMaxPortWidth.
int ConcatenatedWidth(long long sum_of_widths);

}  // namespace blockflow
