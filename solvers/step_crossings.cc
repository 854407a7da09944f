#include "blockflow/solvers/step_crossings.h"

#include <algorithm>

namespace blockflow {

int CrossingDirection(double before, double after, int direction) {
  int d = 0;
  if (before < 0.0 && after >= 0.0) d = 1;
  else if (before == 0.0 && after > 0.0) d = 1;
  else if (before > 0.0 && after <= 0.0) d = -1;
  else if (before == 0.0 && after < 0.0) d = -1;
  if (direction != 0 && d != direction) return 0;
  return d;
}

StepCrossings::StepCrossings(OdeSystem& system)
    : system_(&system), n_(system.num_zero_crossings()),
      directions_(system.zero_crossing_directions()) {
  before_.assign(n_, 0.0);
  after_.assign(n_, 0.0);
  crossed_.assign(n_, 0);
}

void StepCrossings::Begin(double t, const double* x) {
  if (n_ == 0) return;
  system_->CalcZeroCrossings(t, x, before_.data());
}

bool StepCrossings::Check(double t, const double* x) {
  if (n_ == 0) return false;
  system_->CalcZeroCrossings(t, x, after_.data());
  bool any = false;
  for (int i = 0; i < n_; ++i) {
    // A function that starts at exactly zero (just after the event that
    // put it there) has not crossed until it leaves zero.
    crossed_[i] = CrossingDirection(before_[i], after_[i], directions_ ? directions_[i] : 0);
    if (before_[i] == 0.0 && crossed_[i] != 0) crossed_[i] = 0;
    any = any || crossed_[i] != 0;
  }
  std::swap(before_, after_);
  return any;
}

}  // namespace blockflow
