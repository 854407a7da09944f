// pulse_generator: per channel, a train of rectangular pulses in time
// (Simulink's Pulse Generator, time based).
//
//   (no inputs)  ->  y (width)
//
//   y = amplitude  for  delay + k period <= t < delay + k period + w,  k = 0, 1, ...
//   y = 0          otherwise (and before delay),  w = period * width_percent / 100
//
// Its edges are time events (blocks/sources/time_events.h): located by the
// solver at exactly delay + k period (rising) and delay + k period + w
// (falling), event m of a channel at delay + floor(m/2) period + (m odd ?
// w : 0); the output is high when an odd number of edges was reached.
// Continuous by default; with a sample_time the same waveform is sampled
// at the hits and held.
//
// The kernel is blocks/kernels/pulse_generator.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class PulseGenerator final : public Block {
 public:
  struct Pulses {
    std::vector<double> amplitude, period, width_percent, delay;
  };
  // Each parameter has 1 value (for every channel) or one per channel; the
  // longest fixes the width.
  explicit PulseGenerator(std::string name, Pulses p, SampleTime sample_time = SampleTime::Continuous(),
                          bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  // Edge m of channel i, and the edges reached by t.
  double EdgeTime(const BlockContext& c, int i, double m) const;
  double EdgesReached(const BlockContext& c, int i, double t) const;

  int width_;
  int amplitude_, period_, width_percent_, delay_;
};

}  // namespace blockflow
