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
  const size_t n = x_.size();
  return AdvanceFixedSteps("ode4", h_, max_num_steps_, t_stop, {t_, x_, stats_, crossings_, system_}, 4, x,
                           [&](double t, double h) {
    system_->CalcRhs(t, x_.data(), k1_.data());
    for (size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + 0.5 * h * k1_[i];
    system_->CalcRhs(t + 0.5 * h, tmp_.data(), k2_.data());
    for (size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + 0.5 * h * k2_[i];
    system_->CalcRhs(t + 0.5 * h, tmp_.data(), k3_.data());
    for (size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + h * k3_[i];
    system_->CalcRhs(t + h, tmp_.data(), k4_.data());
    for (size_t i = 0; i < n; ++i)
      x_[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
  });
}

}  // namespace blockflow
