// rate_limiter: limits the rate of change of a signal, per channel
// (Simulink's Rate Limiter, in its discrete mode).
//
//   u (width)  ->  y (width)
//
//   rate = (u[k] - y[k-1]) / Ts
//   y[k] = y[k-1] + rising Ts    if rate > rising
//   y[k] = y[k-1] + falling Ts   if rate < falling
//   y[k] = u[k]                  otherwise
//   y[-1] = initial
//
// That is y[k] = y[k-1] + clamp(u[k] - y[k-1], falling Ts, rising Ts),
// with rising >= 0 >= falling. Discrete with period `sample_time` (the Ts
// of the equations); the discrete state is y[k-1]. Direct feedthrough.
// Simulink's continuous mode (the rate against the previous solver step)
// has no counterpart here: the engine's major steps are its hits, not the
// solver's steps, so a continuous input is sampled at the period given.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class RateLimiter final : public Block {
 public:
  struct Rates {
    std::vector<double> rising, falling, initial;
  };
  // Each of `rates` has 1 or `width` values; `sample_time` is a period.
  RateLimiter(std::string name, Rates rates, int width, SampleTime sample_time);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                          AbstractState* abstract) const override;

 private:
  int width_;
  double period_;
  int rising_, falling_, initial_;
};

}  // namespace blockflow
