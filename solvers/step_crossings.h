// Zero crossings for the fixed-step solvers: the sign of each function is
// compared at the ends of every step, and a change (in a counted
// direction) stops the interval at that step's end. The crossing is not
// located inside the step: as in Simulink's fixed-step solvers, a fixed
// step cannot be shortened (docs/solvers.md).
#pragma once

#include <vector>

#include "blockflow/solvers/ode_system.h"

namespace blockflow {

class StepCrossings {
 public:
  explicit StepCrossings(OdeSystem& system);

  bool active() const { return n_ > 0; }
  // At a (re)start: the values at t0, x0.
  void Begin(double t, const double* x);
  // After a step to (t, x): true when a function crossed zero since the
  // last call, in a direction it counts; crossings() then says which.
  bool Check(double t, const double* x);
  const int* crossings() const { return crossed_.data(); }

 private:
  OdeSystem* system_;
  int n_;
  const int* directions_;
  std::vector<double> before_, after_;
  std::vector<int> crossed_;
};

// +1 when g went from below zero to zero or above (or from zero to above),
// -1 the other way, 0 when its sign did not change; direction filters it.
int CrossingDirection(double before, double after, int direction);

}  // namespace blockflow
