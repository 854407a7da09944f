#include "blockflow/solvers/rk4_integrator.h"

#include "blockflow/solvers/fixed_step.h"

namespace blockflow {

Rk4Integrator::Rk4Integrator(OdeSystem& system, double h, long max_num_steps)
    : system_(&system), h_(h), max_num_steps_(max_num_steps), crossings_(system) {
  const size_t n = system.size();
  x_.assign(n, 0.0);
  k1_.assign(n, 0.0);
  k2_.assign(n, 0.0);
  k3_.assign(n, 0.0);
  k4_.assign(n, 0.0);
  tmp_.assign(n, 0.0);
}

void Rk4Integrator::Reset(double t0, const double* x0) {
  t_ = t0;
  for (size_t i = 0; i < x_.size(); ++i) x_[i] = x0[i];
  ++stats_.restarts;
  crossings_.Begin(t0, x_.data());
}

Advance Rk4Integrator::AdvanceTo(double t_stop, double* x) {
  const double span = t_stop - t_;
  const size_t n = x_.size();
  if (span > 0.0) {
    const long steps = CountFixedSteps("ode4", t_, t_stop, h_, max_num_steps_);
    const double h = span / static_cast<double>(steps);
    for (long s = 0; s < steps; ++s) {
      const double t = t_ + static_cast<double>(s) * h;
      system_->CalcRhs(t, x_.data(), k1_.data());
      for (size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + 0.5 * h * k1_[i];
      system_->CalcRhs(t + 0.5 * h, tmp_.data(), k2_.data());
      for (size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + 0.5 * h * k2_[i];
      system_->CalcRhs(t + 0.5 * h, tmp_.data(), k3_.data());
      for (size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + h * k3_[i];
      system_->CalcRhs(t + h, tmp_.data(), k4_.data());
      for (size_t i = 0; i < n; ++i)
        x_[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
      stats_.rhs_evaluations += 4;
      ++stats_.steps;
      if (s + 1 < steps && crossings_.Check(t + h, x_.data())) {
        t_ = t + h;
        ++stats_.zero_crossings;
        for (size_t i = 0; i < n; ++i) x[i] = x_[i];
        return {t_, true};
      }
    }
  }
  t_ = t_stop;
  for (size_t i = 0; i < n; ++i) x[i] = x_[i];
  if (span > 0.0 && crossings_.Check(t_stop, x_.data())) {
    ++stats_.zero_crossings;
    return {t_stop, true};
  }
  return {t_stop, false};
}

}  // namespace blockflow
