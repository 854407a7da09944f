// The kernel of signal_generator (blocks/sources/signal_generator.h), for
// its Calc method and for compiled diagrams. wave: 0 sine, 1 square, 2
// sawtooth (SignalGenerator::Wave); f = hz_per_unit * frequency in Hz. The
// square and the sawtooth read the events reached from the first of each
// channel's modes_per_channel modes (blocks/sources/time_events.h).
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <cmath>
#include <numbers>

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void SignalGeneratorOutput(int wave, int width, int modes_per_channel, double hz_per_unit, double t,
                                  const double* amplitude, const double* frequency, const double* mode,
                                  double* y) {
  for (int i = 0; i < width; ++i) {
    const double a = amplitude[i], f = hz_per_unit * frequency[i];
    switch (wave) {
      case 0: y[i] = a * std::sin(2.0 * std::numbers::pi * f * t); break;
      case 1:  // flips reached: even is the first half period
        y[i] = std::fmod(mode[modes_per_channel * i], 2.0) == 0.0 ? a : -a;
        break;
      default:  // the ramp through 0 at t = k / f, k = the drops reached
        y[i] = 2.0 * a * (f * t - mode[modes_per_channel * i]);
        break;
    }
  }
}

}  // namespace blockflow::kernels
