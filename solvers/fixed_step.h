// How the fixed-step solvers (ode1 to ode8) split an interval between
// major steps into steps of at most h.
#pragma once

namespace blockflow {

// The number of equal steps from t to t_stop > t: (t_stop - t) / h when h
// divides the interval up to a relative 1e-6 (t_k+1 - t_k of two sample
// hits far from 0 carries the rounding of both), else
// ceil((t_stop - t) / h), so that no step crosses t_stop. More than
// max_num_steps steps is a SolverError at t naming `solver`, thrown before
// any step is taken, as CVODE fails with the same option.
long CountFixedSteps(const char* solver, double t, double t_stop, double h,
                     long max_num_steps);

}  // namespace blockflow
