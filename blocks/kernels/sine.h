// The kernel of sine (blocks/sources/sine.h), for its Calc method and for
// compiled diagrams (docs/paper_blocks.md#sine): y = bias + A sin(w t +
// phase), w = 2 pi f, and its exact derivatives.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <cmath>
#include <numbers>

namespace blockflow::kernels {

// Output `port`: 0 y, 1 ydot, 2 yddot.
BLOCKFLOW_KERNEL void SineOutput(int port, int width, double t, const double* amplitude, const double* frequency,
                       const double* phase, const double* bias, double* y) {
  for (int i = 0; i < width; ++i) {
    const double w = 2.0 * std::numbers::pi * frequency[i];
    const double angle = w * t + phase[i];
    switch (port) {
      case 0: y[i] = bias[i] + amplitude[i] * std::sin(angle); break;
      case 1: y[i] = amplitude[i] * w * std::cos(angle); break;
      default: y[i] = -amplitude[i] * w * w * std::sin(angle); break;
    }
  }
}

}  // namespace blockflow::kernels
