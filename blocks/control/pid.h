// pid: a PID controller with a filtered derivative, setpoint weights,
// output limits, anti-windup and an external reset, continuous or discrete
// (Simulink's PID Controller, two degrees of freedom), per channel.
//
//   r (width), y (width, optional: 0) [, reset (1)]  ->  u (width)
//
// Errors: e_p = b r - y,  e_i = r - y,  e_d = c r - y.
// States per channel: xi, the integrator's output, and xf, the derivative
// filter's state (Simulink's "Filter" integrator), with the derivative term
//   d = N (D e_d - xf),  xf' = d          (d = D N s/(s+N) e_d)
// and the unsaturated output
//   parallel: v = P e_p + xi + d          (u = P e + I/s e + D N s/(s+N) e)
//   ideal:    v = P (e_p + xi + d)        (u = P (e + I/s e + D N s/(s+N) e))
//   u = clamp(v, lower, upper)
// The integrator integrates w:
//   xi' = w,  w = I e_i                         anti_windup: none
//             w = 0 while held, else I e_i      clamping: held while u is at a
//                 limit and g I e_i pushes v further past it (g = 1 parallel, P ideal)
//             w = I e_i + Kb (u - v)            back_calculation
//
// Continuous (no sample_time): u feeds through from r and y. With a finite
// limit, zero crossings at v = lower and v = upper hold the output branch
// (a mode, as saturation), and with clamping a third function, g I e_i,
// holds the integrator (a second mode). `reset: rising` adds the port
// reset: when it rises through zero xi and xf return to initial_integrator
// and initial_filter.
//
// Discrete (sample_time a period Ts): the integrator is I F_i(z) and the
// filter D N / (1 + N F_f(z)), F one of forward Euler Ts/(z-1), backward
// Euler Ts z/(z-1), trapezoidal Ts/2 (z+1)/(z-1) (Simulink's formulas).
// A forward-Euler filter needs N Ts < 2 (its pole 1 - N Ts) when D != 0.
// All three are realized as one update with alpha = 0, 1, 1/2:
//   integrator output  yi[k] = s[k] + alpha_i Ts w[k],    s[k+1] = s[k] + Ts w[k]
//   filter             d[k]  = N (D e_d[k] - f[k]) / (1 + alpha_f N Ts),
//                      f[k+1] = f[k] + Ts d[k]
//   v[k] = P e_p + yi + d (parallel), P (e_p + yi + d) (ideal).
// Anti-windup is solved exactly at the hit: v0, v with w = I e_i; clamping
// holds w = 0 when v0 lies past a limit and g I e_i pushes it further;
// back-calculation solves v = v0 + kappa (clamp(v) - v), kappa = g alpha_i
// Ts Kb: v = (v0 + kappa limit) / (1 + kappa) past a limit. The reset is
// read at the hits: a rising edge (previous <= 0 < now, or previous < 0 <=
// now) starts this hit from the initial states, so u feeds through from
// reset too. The kernel is blocks/kernels/pid.h (the continuous form's
// output and derivatives compile).
#pragma once

#include <string>
#include <vector>

#include "blockflow/blocks/kernels/pid.h"
#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Pid final : public Block {
 public:
  enum class Form { kParallel, kIdeal };
  enum class AntiWindup { kNone, kClamping, kBackCalculation };
  enum class Method { kForwardEuler, kBackwardEuler, kTrapezoidal };

  // Per-channel gains and settings; each vector has 1 or `width` values.
  struct Gains {
    std::vector<double> p{1.0}, i{1.0}, d{0.0}, n{100.0};
    std::vector<double> b{1.0}, c{1.0};
    std::vector<double> lower, upper;  // empty: no limit
    std::vector<double> kb{1.0};
    std::vector<double> initial_integrator{0.0}, initial_filter{0.0};
  };
  struct Options {
    Form form = Form::kParallel;
    AntiWindup anti_windup = AntiWindup::kNone;
    bool reset = false;  // external reset, rising
    Method integrator_method = Method::kForwardEuler;
    Method filter_method = Method::kForwardEuler;
    bool locate_crossings = true;
  };

  // `sample_time` is continuous or discrete with a period.
  Pid(std::string name, Gains gains, Options options, int width, SampleTime sample_time);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* u) const override;
  void CalcDerivatives(const BlockContext& c, double* xdot) const override;
  void CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                          AbstractState* abstract) const override;
  void SetInitialState(const BlockContext& c, double* x0, double* xd0,
                       AbstractState* abstract) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;
  // The continuous form only (the discrete one is computed at its hits).
  bool EmitOutput(BlockCode& code, int port) const override;
  bool EmitDerivatives(BlockCode& code) const override;

 private:
  // The signals of channel i at one instant.
  struct Channel {
    double e_i;   // r - y
    double a;     // v without the integrator's share: P e_p + d (ideal: P (e_p + d))
    double g;     // v = a + g * integrator output
    double d;     // the derivative term
    double w;     // the integrator's free input, I e_i
    double push;  // the integrator's push on v, g I e_i
    // The unlimited output with the integrator's output xi.
    double V(double xi) const { return a + g * xi; }
  };
  Channel Signals(const BlockContext& c, int i, double xf) const;
  // Every channel's discrete hit: u and the next states (either may be null).
  void DiscreteHits(const BlockContext& c, double* u, double* xd_next) const;
  // The states at the start and after a reset: xi, xf per channel.
  void InitialStates(const BlockContext& c, double* x) const;
  // One discrete hit of channel i from states (s, f): u, and the next states.
  void DiscreteHit(const BlockContext& c, int i, double s, double f, double* u, double* s_next,
                   double* f_next) const;
  bool ResetRises(const BlockContext& c) const;  // discrete
  // The arguments of the continuous kernels (blocks/kernels/pid.h) from the
  // gains on: the gains, r, y, the modes (nullptr without a limit), x.
  std::string KernelArguments(const BlockCode& code) const;
  kernels::PidGains KernelGains(const BlockContext& c) const;
  // Continuous: the output branch (-1, 0, +1) and whether the integrator is
  // held, from the signals (at t = 0 and after a reset).
  void ModesFromSignals(const BlockContext& c, const double* x, double* mode) const;

  int width_;
  Options options_;
  bool discrete_;
  bool limited_ = false;  // a finite limit in some channel
  double period_ = 0.0;
  int p_, i_, d_, n_, b_, c_, lower_, upper_, kb_, initial_integrator_, initial_filter_;
  int r_port_ = 0, y_port_ = 1, reset_port_ = -1;
  int limit_g_ = 0;      // the first limit function (after the reset function)
  int per_channel_ = 0;  // limit functions per channel: 2, or 3 with clamping
};

}  // namespace blockflow
