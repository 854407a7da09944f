// ramp: per channel, a ramp that starts at `start_time`.
//
//   (no inputs)  ->  y (width)
//
//   y = initial_output + slope (t - start_time)   for t >= start_time
//   y = initial_output                            before
//
// Continuous by default (a function of t); with a sample_time it is
// sampled and held.
//
// The kernel is blocks/kernels/ramp.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Ramp final : public Block {
 public:
  // Each parameter has 1 value (used for every channel) or one per channel;
  // the longest fixes the width.
  Ramp(std::string name, std::vector<double> slope, std::vector<double> start_time,
       std::vector<double> initial_output, SampleTime sample_time = SampleTime::Continuous());

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  int width_;
  int slope_, start_time_, initial_output_;
};

}  // namespace blockflow
