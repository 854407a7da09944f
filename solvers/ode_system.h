// The interface between a continuous solver and what it integrates.
#pragma once

#include <stdexcept>
#include <string>

namespace blockflow {

// x' = f(t, x), of fixed size.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  // Computes xdot = f(t, x). May throw RecoverableRhsError to ask the solver
  // for a smaller step, or any other exception to stop the run.
  virtual void CalcRhs(double t, const double* x, double* xdot) = 0;

  // Zero-crossing functions g(t, x) whose sign changes the solver locates
  // (docs/solvers.md). Each has a direction: +1 only rising crossings
  // count, -1 only falling ones, 0 both.
  virtual int num_zero_crossings() const { return 0; }
  virtual const int* zero_crossing_directions() const { return nullptr; }
  virtual void CalcZeroCrossings(double t, const double* x, double* g) {
    (void)t, (void)x, (void)g;
  }

  // A compiled form of fixed-step method `method`'s steps ("ode4"), when
  // the system has one (docs/compiled.md): `steps` steps of h from t0,
  // advancing x in place with the method's own arithmetic. After each step
  // but the last, `after_step(context, t, x)` (when not null) is asked
  // whether to stop there; if it says so, *stopped is set. Returns the
  // steps taken: 0 when the system has no compiled form, fewer when it
  // stopped or when the next step's state would not be finite, a step the
  // solver then takes itself.
  using StepHook = bool (*)(void* context, double t, const double* x);
  virtual long CompiledSteps(const char* method, double t0, double h, long steps, double* x, StepHook after_step,
                             void* context, bool* stopped) {
    (void)method, (void)t0, (void)h, (void)steps, (void)x, (void)after_step, (void)context, (void)stopped;
    return 0;
  }
};

// Thrown by CalcRhs when the step may succeed if retried smaller (a value
// that is not finite, say). Solvers that cannot retry treat it as fatal.
class RecoverableRhsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A failure of the continuous solver, at simulated time `time`.
// `state_index` is the component with the largest weighted local error
// when the solver can tell, or -1.
class SolverError : public std::runtime_error {
 public:
  SolverError(double time, std::string message, int state_index = -1)
      : std::runtime_error(std::move(message)), time_(time),
        state_index_(state_index) {}
  double time() const { return time_; }
  int state_index() const { return state_index_; }

 private:
  double time_;
  int state_index_;
};

}  // namespace blockflow
