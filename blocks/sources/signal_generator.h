// signal_generator: per channel, a sine, square or sawtooth wave (Simulink's
// Signal Generator, without its random wave).
//
//   (no inputs)  ->  y (width)
//
//   sine:      y = A sin(2 pi f t)
//   square:    y = A for frac(f t) < 1/2, else -A        (A sign(sin(2 pi f t)), +A at t = 0)
//   sawtooth:  y = 2 A (f t - floor(f t + 1/2))          (0 at t = 0, rising, -A..A)
//
// f in Hz, or w / (2 pi) with `units: rad/s` (Simulink's units choice;
// the default here is Hz, as `sine`'s frequency). The square's flips at t
// = m / (2 f) and the sawtooth's drops at t = (m + 1/2) / f (m = 1, 2, ...
// and m = 0, 1, ...) are time events (blocks/sources/time_events.h): the
// solver locates them, and between two events the output is the smooth
// branch of the events reached (the sawtooth's ramp of its period).
// Continuous by default; with a sample_time it is sampled and held.
//
// The kernel is blocks/kernels/signal_generator.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class SignalGenerator final : public Block {
 public:
  enum class Wave { kSine, kSquare, kSawtooth };

  // `frequency` in Hz, or in rad/s when `rad_per_s`.
  SignalGenerator(std::string name, Wave wave, std::vector<double> amplitude, std::vector<double> frequency,
                  bool rad_per_s = false, SampleTime sample_time = SampleTime::Continuous(),
                  bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  // Event m of channel i in time (the square's flip m + 1, the sawtooth's
  // drop m), and the events reached by t.
  double EventTime(const BlockContext& c, int i, double m) const;
  double EventsReached(const BlockContext& c, int i, double t) const;

  Wave wave_;
  double hz_per_unit_;  // f in Hz = hz_per_unit_ * frequency
  int width_;
  int amplitude_, frequency_;
};

}  // namespace blockflow
