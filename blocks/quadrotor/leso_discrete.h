// The discrete LESO of Miklosovic, Radke and Gao (docs/paper_blocks.md#leso), one channel.
//
// The ZOH model of the extended plant z = [y, y', f] with period T,
//
//   Phi = [[1, T, T^2/2], [0, 1, T], [0, 0, 1]],   Gamma = [b T^2/2, b T, 0],
//
// is exact for a constant f. The current estimator predicts from the last
// hit and corrects with the sample of this hit:
//
//   zbar = Phi z[k-1] + Gamma u[k-1],   z[k] = zbar + Lc (y[k] - zbar_1),
//   Lc = [1 - beta^3, 3 (1 - beta)^2 (1 + beta) / (2 T), (1 - beta)^3 / T^2],
//
// with beta = exp(-omega_o T), which places the three eigenvalues of the
// error matrix (I - Lc C) Phi at beta. Nothing here allocates.
#pragma once

#include <cmath>

namespace blockflow::leso_discrete {

// Lc for bandwidth omega_o (rad/s) and period T (s).
inline void CorrectorGains(double omega_o, double period, double lc[3]) {
  const double beta = std::exp(-omega_o * period);
  const double q = 1.0 - beta;
  lc[0] = 1.0 - beta * beta * beta;
  lc[1] = 3.0 * q * q * (1.0 + beta) / (2.0 * period);
  lc[2] = q * q * q / (period * period);
}

// z[k] (3 values) from z[k-1], u[k-1] and y[k].
inline void CurrentEstimate(const double* z_prev, double u_prev, double y, double omega_o,
                            double b, double period, double* z) {
  const double t = period, half_t2 = 0.5 * period * period;
  const double zbar1 = z_prev[0] + t * z_prev[1] + half_t2 * z_prev[2] + b * half_t2 * u_prev;
  const double zbar2 = z_prev[1] + t * z_prev[2] + b * t * u_prev;
  const double zbar3 = z_prev[2];
  double lc[3];
  CorrectorGains(omega_o, period, lc);
  const double innovation = y - zbar1;
  z[0] = zbar1 + lc[0] * innovation;
  z[1] = zbar2 + lc[1] * innovation;
  z[2] = zbar3 + lc[2] * innovation;
}

}  // namespace blockflow::leso_discrete
