// The kernel of pulse_generator (blocks/sources/pulse_generator.h), for
// its Calc method and for compiled diagrams: channel i is high when the
// edges reached, its first mode of modes_per_channel (the time events of
// blocks/sources/time_events.h; docs/semantics.md, "Zero crossings and
// modes"), are odd in number.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <cmath>

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void PulseGeneratorOutput(int width, int modes_per_channel, const double* amplitude,
                                 const double* mode, double* y) {
  for (int i = 0; i < width; ++i) {
    const double edges = mode[modes_per_channel * i];
    y[i] = std::fmod(edges, 2.0) == 1.0 ? amplitude[i] : 0.0;
  }
}

}  // namespace blockflow::kernels
