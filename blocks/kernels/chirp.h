// The kernel of chirp (blocks/sources/chirp.h), for its Calc method and
// for compiled diagrams: y = A sin(phi), phi = 2 pi (f0 + (f1 - f0) t /
// (2 T)) t, and its exact derivatives.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <cmath>
#include <numbers>

namespace blockflow::kernels {

// Output `port`: 0 y, 1 ydot, 2 yddot.
BLOCKFLOW_KERNEL void ChirpOutput(int port, int width, double t, const double* amplitude, const double* f0,
                        const double* target_time, const double* f1, double* y) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  for (int i = 0; i < width; ++i) {
    const double rate = (f1[i] - f0[i]) / target_time[i];  // Hz/s
    const double phi = kTwoPi * (f0[i] + 0.5 * rate * t) * t;
    const double dphi = kTwoPi * (f0[i] + rate * t);
    switch (port) {
      case 0: y[i] = amplitude[i] * std::sin(phi); break;
      case 1: y[i] = amplitude[i] * dphi * std::cos(phi); break;
      default: y[i] = amplitude[i] * (kTwoPi * rate * std::cos(phi) - dphi * dphi * std::sin(phi)); break;
    }
  }
}

}  // namespace blockflow::kernels
