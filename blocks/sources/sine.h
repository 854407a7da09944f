// sine: per channel, y = bias + A sin(2 pi f t + phase) (docs/paper_blocks.md#sine).
//
//   (no inputs)  ->  y, ydot, yddot (width each)
//
//   ydot  =  A w cos(w t + phase)
//   yddot = -A w^2 sin(w t + phase),   w = 2 pi f
//
// The derivatives are exact, so a law that needs the reference's rate and
// acceleration gets them without differencing. Continuous by default (a
// function of t); with a sample_time it is sampled and held.
//
// The kernel is blocks/kernels/sine.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Sine final : public Block {
 public:
  // Each parameter has 1 value (used for every channel) or one per channel;
  // the longest fixes the width. `frequency` is in Hz, `phase` in rad.
  Sine(std::string name, std::vector<double> amplitude, std::vector<double> frequency,
       std::vector<double> phase, std::vector<double> bias,
       SampleTime sample_time = SampleTime::Continuous());

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  int width_;
  int amplitude_, frequency_, phase_, bias_;
};

}  // namespace blockflow
