// chirp: per channel, a linear swept-frequency sine (Simulink's Chirp
// Signal), with its exact derivatives.
//
//   (no inputs)  ->  y, ydot, yddot (width each)
//
//   y     = A sin(phi),  phi = 2 pi (f0 + (f1 - f0) t / (2 T)) t
//   ydot  = A phi' cos(phi),                 phi'  = 2 pi (f0 + (f1 - f0) t / T)
//   yddot = A (phi'' cos(phi) - phi'^2 sin(phi)),  phi'' = 2 pi (f1 - f0) / T
//
// The instantaneous frequency phi' / (2 pi) goes from f0 at t = 0 to f1 at
// the target time T, and on past T at the same rate, as Simulink's block
// keeps sweeping. Continuous by default; with a sample_time it is sampled
// and held.
//
// The kernel is blocks/kernels/chirp.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Chirp final : public Block {
 public:
  struct Sweep {
    std::vector<double> amplitude, initial_frequency, target_time, target_frequency;
  };
  // Each parameter has 1 value (for every channel) or one per channel; the
  // longest fixes the width. Frequencies in Hz.
  explicit Chirp(std::string name, Sweep sweep, SampleTime sample_time = SampleTime::Continuous());

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  int width_;
  int amplitude_, initial_frequency_, target_time_, target_frequency_;
};

}  // namespace blockflow
