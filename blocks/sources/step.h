// step: per channel, y = final for t >= time, else initial (docs/paper_blocks.md#step).
//
//   (no inputs)  ->  y, ydot, yddot (width each; the derivatives are 0)
//
// A step at t = 0 already has its final value at the first hit. Times
// within 1e-12 of `time` count as reached, like coinciding hits. Continuous
// by default (a function of t); with a sample_time it is sampled and held.
// A zero crossing a channel at t = time (rising): its mode (before, after)
// switches there, so that a solver's evaluations at the end of an interval
// that ends at the step still see the value before it, and a step inside
// an interval is located (docs/semantics.md, "Zero crossings and modes").
//
// The kernel is blocks/kernels/step.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Step final : public Block {
 public:
  Step(std::string name, std::vector<double> time, std::vector<double> initial,
       std::vector<double> final_value, SampleTime sample_time = SampleTime::Continuous(),
       bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  // Every step time is behind c's time: g = t - time stays positive.
  bool ZeroCrossingsSpent(const BlockContext& c) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  int width_;
  int time_, initial_, final_;
};

}  // namespace blockflow
