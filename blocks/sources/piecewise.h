// piecewise: a reference made of levels, each held until the next time
// (docs/paper_blocks.md#piecewise).
//
//   (no inputs)  ->  y, ydot, yddot (width each; the derivatives are 0)
//
// `points` lists rows [t, value] (one value for every channel) or
// [t, v0, v1, ...] (one per channel), with increasing times:
// y = the value of the last row whose time has been reached (times within
// 1e-12 count as reached, as for step); before the first time, the first
// row's value. Continuous by default (a function of t).
//
// The kernel is blocks/kernels/piecewise.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Piecewise final : public Block {
 public:
  // times[k] and values[k * width + i] (row k, channel i).
  Piecewise(std::string name, std::vector<double> times, std::vector<double> values, int width,
            SampleTime sample_time = SampleTime::Continuous());

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  int width_;
  int rows_;
  int points_;
};

}  // namespace blockflow
