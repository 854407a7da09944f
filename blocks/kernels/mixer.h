// The kernel of mixer (blocks/quadrotor/mixer.h), for its Calc method and
// for compiled diagrams (docs/paper_blocks.md#mixer). Each parameter
// pointer points at one value.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <cmath>

namespace blockflow::kernels {

BLOCKFLOW_KERNEL void MixerOutput(const double* arm, const double* thrust, const double* moment,
                        const double* speed_min, const double* speed_max, const double* u,
                        double* omega) {
  const double l = arm[0], k_thrust = thrust[0], k_moment = moment[0];
  const double omega_min = speed_min[0], omega_max = speed_max[0];
  const double s = u[0] / k_thrust, a = u[1] / (l * k_thrust), b = u[2] / (l * k_thrust);
  const double yaw = u[3] / k_moment;
  const double even = 0.5 * (s + yaw);  // w2 + w4
  const double odd = 0.5 * (s - yaw);   // w1 + w3
  const double w[4] = {0.5 * (odd - b), 0.5 * (even - a), 0.5 * (odd + b), 0.5 * (even + a)};
  // Tested against the limits' squares; a clamped rotor gets the limit itself.
  const double w_min = omega_min * omega_min, w_max = omega_max * omega_max;
  for (int i = 0; i < 4; ++i)
    omega[i] = w[i] <= w_min ? omega_min : w[i] >= w_max ? omega_max : std::sqrt(w[i]);
}

}  // namespace blockflow::kernels
