// The kernel of clock (blocks/sources/clock.h), for its Calc method and
// for compiled diagrams: y = t.
#pragma once

namespace blockflow::kernels {

inline void ClockOutput(double t, double* y) { y[0] = t; }

}  // namespace blockflow::kernels
