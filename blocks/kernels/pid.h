// The kernel of pid (blocks/control/pid.h), for its Calc methods and for
// compiled diagrams: the signals of one channel, and the continuous form's
// output and derivatives. The states of channel i are x[2i] = xi (the
// integrator's output) and x[2i + 1] = xf (the derivative filter's); its
// modes, with a finite limit, mode[2i] (the output's band: -1, 0, +1) and
// mode[2i + 1] (the integrator held by clamping) (docs/semantics.md, "Zero
// crossings and modes"). anti_windup: 0 none, 1 clamping, 2
// back_calculation (Pid::AntiWindup).
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

namespace blockflow::kernels {

// One channel's signals at one instant (Pid::Channel).
struct PidChannelSignals {
  double e_i;   // r - y
  double a;     // v without the integrator's share
  double g;     // v = a + g * integrator output
  double d;     // the derivative term
  double w;     // the integrator's free input, I e_i
  double push;  // the integrator's push on v, g I e_i
};

// `filter_divisor`: whether d is divided by 1 + alpha_f N Ts (discrete).
BLOCKFLOW_KERNEL PidChannelSignals PidSignals(bool ideal, bool filter_divisor, double alpha_f, double period, double r,
                                    double y, double p, double gain_i, double gain_d, double n, double b,
                                    double c, double xf) {
  const double e_p = b * r - y;
  const double e_d = c * r - y;
  double d = n * (gain_d * e_d - xf);
  if (filter_divisor) d /= 1.0 + alpha_f * n * period;
  PidChannelSignals s;
  s.e_i = r - y;
  s.d = d;
  if (!ideal) {
    s.a = p * e_p + d;
    s.g = 1.0;
  } else {
    s.a = p * (e_p + d);
    s.g = p;
  }
  s.w = gain_i * s.e_i;
  s.push = s.g * gain_i * s.e_i;
  return s;
}

// gains: P, I, D, N, b, c, lower, upper, Kb (width values each).
struct PidGains {
  const double *p, *i, *d, *n, *b, *c, *lower, *upper, *kb;
};

// The continuous form's u. mode is read only when `limited`.
BLOCKFLOW_KERNEL void PidOutput(int width, bool ideal, bool limited, PidGains k, const double* r, const double* y,
                      const double* mode, const double* x, double* u) {
  for (int i = 0; i < width; ++i) {
    const PidChannelSignals sg =
        PidSignals(ideal, false, 0.0, 0.0, r[i], y[i], k.p[i], k.i[i], k.d[i], k.n[i], k.b[i], k.c[i], x[2 * i + 1]);
    const double v = sg.a + sg.g * x[2 * i];
    u[i] = !limited ? v : mode[2 * i] > 0.0 ? k.upper[i] : mode[2 * i] < 0.0 ? k.lower[i] : v;
  }
}

// The continuous form's [xi', xf'] per channel. mode is read only with an
// anti-windup (which needs a limit).
BLOCKFLOW_KERNEL void PidDerivatives(int width, bool ideal, int anti_windup, PidGains k, const double* r, const double* y,
                           const double* mode, const double* x, double* xdot) {
  for (int i = 0; i < width; ++i) {
    const PidChannelSignals sg =
        PidSignals(ideal, false, 0.0, 0.0, r[i], y[i], k.p[i], k.i[i], k.d[i], k.n[i], k.b[i], k.c[i], x[2 * i + 1]);
    double w = sg.w;
    if (anti_windup == 1 && mode[2 * i + 1] != 0.0) w = 0.0;
    if (anti_windup == 2 && mode[2 * i] != 0.0)
      w += k.kb[i] * ((mode[2 * i] > 0.0 ? k.upper[i] : k.lower[i]) - (sg.a + sg.g * x[2 * i]));
    xdot[2 * i] = w;
    xdot[2 * i + 1] = sg.d;
  }
}

}  // namespace blockflow::kernels
