#include "blockflow/solvers/auto_integrator.h"

#include <algorithm>
#include <sstream>

namespace blockflow {

namespace {

SolverConfig As(SolverConfig config, SolverConfig::Type type) {
  config.type = type;
  // A stiff problem needs Newton's iteration: fixed point converges only
  // for steps as short as an explicit method's.
  config.iteration = SolverConfig::Iteration::kNewton;
  return config;
}

}  // namespace

AutoIntegrator::AutoIntegrator(OdeSystem& system, const SolverConfig& config)
    : system_(&system), config_(config), ode45_(system, As(config, SolverConfig::Type::kOde45)) {}

void AutoIntegrator::ForgetStepSize() {
  ode45_.ForgetStepSize();
  if (bdf_) bdf_->ForgetStepSize();
}

void AutoIntegrator::Reset(double t0, const double* x0) {
  // A restart before the switch is a new run: it starts with ode45 again.
  if (on_bdf_ && t0 < switch_time_) on_bdf_ = false;
  if (on_bdf_)
    bdf_->Reset(t0, x0);
  else
    ode45_.Reset(t0, x0);
}

Advance AutoIntegrator::AdvanceTo(double t_stop, double* x) {
  if (on_bdf_) return bdf_->AdvanceTo(t_stop, x);
  long taken = 0;  // ode45's steps in this interval
  while (true) {
    const long budget = std::min(kStiffSteps, config_.max_num_steps - taken);
    const SolverStats before = ode45_.stats();
    bool exhausted = false;
    const Advance reached = ode45_.AdvanceWithin(t_stop, x, budget, &exhausted);
    if (!exhausted) return reached;
    const SolverStats after = ode45_.stats();
    const long steps = after.steps - before.steps;
    const long rejected = after.failed_steps - before.failed_steps;
    taken += steps;
    const double n = system_->size();
    if (rejected >= kMinRejected && n * n * 8.0 <= kMaxDenseMatrixBytes) {
      SwitchToBdf(reached.t, x, steps, rejected);
      return bdf_->AdvanceTo(t_stop, x);
    }
    if (rejected >= kMinRejected && notes_.empty()) {
      std::ostringstream os;
      os << "auto: the problem looks stiff at t = " << reached.t << " s (ode45 took " << steps
         << " steps in one interval without finishing it), but " << system_->size()
         << " states are too many for ode15s's dense Newton matrix; staying on ode45";
      notes_ = os.str();
    }
    if (taken >= config_.max_num_steps) {
      std::ostringstream os;
      os << "auto (ode45) took max_num_steps = " << config_.max_num_steps
         << " steps without reaching t = " << t_stop << " s";
      throw SolverError(reached.t, os.str());
    }
  }
}

void AutoIntegrator::SwitchToBdf(double t, const double* x, long steps, long rejected) {
  if (!bdf_)
    bdf_ = std::make_unique<CvodeIntegrator>(*system_, As(config_, SolverConfig::Type::kOde15s));
  bdf_->Reset(t, x);
  on_bdf_ = true;
  switch_time_ = t;
  std::ostringstream os;
  os << "auto: switched to ode15s at t = " << t << " s: ode45 took " << steps
     << " steps in one interval without finishing it, " << rejected
     << " of them rejected, the problem looks stiff";
  notes_ = os.str();
}

const int* AutoIntegrator::crossings() const {
  return on_bdf_ ? bdf_->crossings() : ode45_.crossings();
}

SolverStats AutoIntegrator::stats() const {
  SolverStats s = ode45_.stats();
  if (bdf_) {
    const SolverStats b = bdf_->stats();
    s.steps += b.steps;
    s.rhs_evaluations += b.rhs_evaluations;
    s.jacobian_evaluations += b.jacobian_evaluations;
    s.restarts += b.restarts;
    s.failed_steps += b.failed_steps;
    s.zero_crossings += b.zero_crossings;
  }
  return s;
}

}  // namespace blockflow
