// How the fixed-step solvers (ode1 to ode8) split an interval between
// major steps into steps of at most h.
#pragma once

#include <vector>

#include "blockflow/solvers/solver_config.h"
#include "blockflow/solvers/step_crossings.h"

namespace blockflow {

// The number of equal steps from t to t_stop > t: (t_stop - t) / h when h
// divides the interval up to a relative 1e-6 (t_k+1 - t_k of two sample
// hits far from 0 carries the rounding of both), else
// ceil((t_stop - t) / h), so that no step crosses t_stop. More than
// max_num_steps steps is a SolverError at t naming `solver`, thrown before
// any step is taken, as CVODE fails with the same option.
long CountFixedSteps(const char* solver, double t, double t_stop, double h,
                     long max_num_steps);

// What a fixed-step solver keeps between calls: its time and state (the
// solver's own members), its statistics and its crossings.
struct FixedStepState {
  double& t;
  std::vector<double>& x;
  SolverStats& stats;
  StepCrossings& crossings;
  // Asked to take the steps first (OdeSystem::CompiledSteps), checking
  // the crossings between them; nullptr: never.
  OdeSystem* compiled = nullptr;
};

// OdeSystem::StepHook for a compiled form's steps: StepCrossings::Check.
inline bool CheckStepCrossings(void* crossings, double t, const double* x) {
  return static_cast<StepCrossings*>(crossings)->Check(t, x);
}

// ContinuousSolver::AdvanceTo for a fixed-step method: from s.t to t_stop
// in CountFixedSteps' equal steps, each `step(t, h)` advancing s.x and
// costing `evaluations` right-hand sides; stops at the end of a step where
// s.crossings finds a zero crossing. Writes the state into x. The steps
// s.compiled takes (all of them, or up to a crossing, or up to one whose
// state would not be finite) are the same steps, taken by compiled code.
template <class Step>
Advance AdvanceFixedSteps(const char* solver, double h_max, long max_num_steps, double t_stop,
                          FixedStepState s, long evaluations, double* x, Step&& step) {
  StepCrossings& crossings = s.crossings;
  const double span = t_stop - s.t;
  const size_t n = s.x.size();
  if (span > 0.0) {
    const long steps = CountFixedSteps(solver, s.t, t_stop, h_max, max_num_steps);
    const double h = span / static_cast<double>(steps);
    // Stops the interval at the end of step k, where a function crossed.
    auto stop_after = [&](long k) -> Advance {
      const double t = s.t + static_cast<double>(k) * h;
      s.t = t + h;
      ++s.stats.zero_crossings;
      for (size_t i = 0; i < n; ++i) x[i] = s.x[i];
      return {s.t, true};
    };
    long k = 0;
    if (s.compiled) {
      bool crossed = false;
      k = s.compiled->CompiledSteps(solver, s.t, h, steps, s.x.data(),
                                    crossings.active() ? &CheckStepCrossings : nullptr, &crossings, &crossed);
      s.stats.rhs_evaluations += evaluations * k;
      s.stats.steps += k;
      if (crossed) return stop_after(k - 1);
    }
    for (; k < steps; ++k) {
      const double t = s.t + static_cast<double>(k) * h;
      step(t, h);
      s.stats.rhs_evaluations += evaluations;
      ++s.stats.steps;
      if (k + 1 < steps && crossings.Check(t + h, s.x.data())) return stop_after(k);
    }
  }
  s.t = t_stop;
  for (size_t i = 0; i < n; ++i) x[i] = s.x[i];
  if (span > 0.0 && crossings.Check(t_stop, s.x.data())) {
    ++s.stats.zero_crossings;
    return {t_stop, true};
  }
  return {t_stop, false};
}

}  // namespace blockflow
