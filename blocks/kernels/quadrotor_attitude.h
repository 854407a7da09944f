// The kernel of quadrotor_attitude (blocks/quadrotor/quadrotor_attitude.h),
// for its Calc methods and for compiled diagrams (docs/paper_blocks.md#quadrotor_attitude).
// x = [phi, theta, psi, phi', theta', psi']; ixx, iyy, izz point at the
// nominal inertias and scale at inertia_scale (3 values).
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

// The angular accelerations [phi'', theta'', psi''] into a.
BLOCKFLOW_KERNEL void QuadrotorAttitudeAccel(const double* ixx_nominal, const double* iyy_nominal,
                                   const double* izz_nominal, const double* scale, const double* x,
                                   const double* tau, const double* dist, double* a) {
  const double* rate = x + 3;
  const double ixx = ixx_nominal[0] * scale[0];
  const double iyy = iyy_nominal[0] * scale[1];
  const double izz = izz_nominal[0] * scale[2];
  const double inv_x = 1.0 / ixx, inv_y = 1.0 / iyy, inv_z = 1.0 / izz;
  a[0] = ((iyy - izz) * rate[1] * rate[2] + tau[0]) * inv_x + dist[0];
  a[1] = ((izz - ixx) * rate[0] * rate[2] + tau[1]) * inv_y + dist[1];
  a[2] = ((ixx - iyy) * rate[0] * rate[1] + tau[2]) * inv_z + dist[2];
}

// Output `port`: 0 angles, 1 rates, 2 accel.
BLOCKFLOW_KERNEL void QuadrotorAttitudeOutput(int port, const double* ixx, const double* iyy, const double* izz,
                                    const double* scale, const double* x, const double* tau,
                                    const double* dist, double* y) {
  if (port == 2) {
    QuadrotorAttitudeAccel(ixx, iyy, izz, scale, x, tau, dist, y);
    return;
  }
  const double* part = port == 1 ? x + 3 : x;
  for (int i = 0; i < 3; ++i) y[i] = part[i];
}

BLOCKFLOW_KERNEL void QuadrotorAttitudeDerivatives(const double* ixx, const double* iyy, const double* izz,
                                         const double* scale, const double* x, const double* tau,
                                         const double* dist, double* xdot) {
  for (int i = 0; i < 3; ++i) xdot[i] = x[3 + i];
  QuadrotorAttitudeAccel(ixx, iyy, izz, scale, x, tau, dist, xdot + 3);
}

}  // namespace blockflow::kernels
