// The kernel of rotors (blocks/quadrotor/rotors.h), for its Calc methods
// and for compiled diagrams (docs/paper_blocks.md#mixer). speed is the
// rotors' speeds (the input, or the state with a motor lag); each
// parameter pointer points at one value.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

// Output `port`: 0 U (4 values), 1 tau (3).
BLOCKFLOW_KERNEL void RotorsOutput(int port, const double* arm, const double* thrust, const double* moment,
                         const double* speed, double* y) {
  const double l = arm[0], k_thrust = thrust[0], k_moment = moment[0];
  double w[4];
  for (int i = 0; i < 4; ++i) w[i] = speed[i] * speed[i];
  const double torque[3] = {l * k_thrust * (w[3] - w[1]), l * k_thrust * (w[2] - w[0]),
                            k_moment * (w[1] + w[3] - w[0] - w[2])};
  double* out = y;
  if (port == 0) *out++ = k_thrust * (w[0] + w[1] + w[2] + w[3]);
  for (int i = 0; i < 3; ++i) out[i] = torque[i];
}

// The motor lag: Omega' = (omega - Omega) / tau_motor.
BLOCKFLOW_KERNEL void RotorsDerivatives(const double* tau_motor, const double* command, const double* speed,
                              double* xdot) {
  for (int i = 0; i < 4; ++i) xdot[i] = (command[i] - speed[i]) / tau_motor[0];
}

}  // namespace blockflow::kernels
