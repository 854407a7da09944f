// The kernel of coulomb_viscous_friction
// (blocks/nonlinear/coulomb_viscous_friction.h), for its Calc method and
// for compiled diagrams (docs/compiled.md): the mode of a channel is the
// held sign of u.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void CoulombViscousFrictionOutput(int width, const double* offset, const double* gain,
                                         const double* sign, const double* u, double* y) {
  for (int i = 0; i < width; ++i) y[i] = gain[i] * u[i] + offset[i] * sign[i];
}

}  // namespace blockflow::kernels
