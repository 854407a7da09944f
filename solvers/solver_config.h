// Options of the continuous solver, from a diagram's `solver:` section
// (docs/semantics.md gives the defaults).
#pragma once

#include <memory>
#include <string>

#include "blockflow/solvers/ode_system.h"

namespace blockflow {

struct SolverStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  long restarts = 0;
  long failed_steps = 0;    // steps rejected by the error test or the nonlinear solver
  long zero_crossings = 0;  // AdvanceTo calls that stopped at a located crossing
};

struct SolverConfig {
  // Simulink's names (docs/solvers.md): variable step explicit (ARKODE
  // ERKStep), variable step implicit (CVODE, ARKODE ARKStep), fixed step.
  // The order is that of the choices in solver_options.cc.
  enum class Type {
    kAuto,     // ode45, switching to ode15s when the problem proves stiff
    kOde45,    // Dormand-Prince 5(4)
    kOde23,    // Bogacki-Shampine 3(2)
    kOde78,    // Fehlberg 8(7)
    kOde15s,   // CVODE BDF
    kOde113,   // CVODE Adams-Moulton
    kOde23tb,  // ARKODE TR-BDF2 (ESDIRK 3 stages, order 2)
    kCvode,    // CVODE with `method` (bdf or adams)
    kOde1,     // Euler
    kOde2,     // Heun
    kOde3,     // Bogacki-Shampine 3
    kOde4,     // classical Runge-Kutta 4
    kOde5,     // Dormand-Prince 5
    kOde8,     // Fehlberg 8
  };
  enum class Method { kBdf, kAdams };
  enum class Iteration { kNewton, kFixedPoint };

  Type type = Type::kAuto;
  Method method = Method::kBdf;           // type cvode only
  Iteration iteration = Iteration::kNewton;  // implicit (CVODE, ode23tb); Newton uses a dense solver
  double rtol = 1e-6;
  double atol = 1e-8;
  double max_step = 0.0;       // 0: no limit
  long max_num_steps = 100000; // per interval between major steps (every solver)
  // kOnChange restarts the solver at a major step only when an output that
  // is held between major steps changed there (docs/semantics.md allows it);
  // kAlways restarts at every major step.
  enum class Restart { kOnChange, kAlways };
  Restart restart = Restart::kOnChange;
  double h = 1e-3;             // fixed-step solvers' step
  double initial_step = 0.0;   // variable step: the first step; 0: the solver's estimate
  // Crossings located within a time tolerance of each other, one after
  // another, beyond this many: the run stops naming the block (Zeno).
  long max_consecutive_crossings = 1000;
  // kLocal: each block's own `zero_crossing` setting; kOff: none anywhere.
  enum class ZeroCrossing { kLocal, kOff };
  ZeroCrossing zero_crossing = ZeroCrossing::kLocal;

  // Throws std::invalid_argument saying what is wrong.
  void Validate() const;
};

// The most memory an implicit solver's dense Newton matrix may take (N^2
// doubles): a diagram beyond it is refused one (engine/simulation_options.cc),
// and auto does not switch to one.
constexpr double kMaxDenseMatrixBytes = double{1 << 30};

bool IsFixedStep(SolverConfig::Type type);
// CVODE's method for a CVODE type (ode15s, ode113, cvode).
bool IsCvode(SolverConfig::Type type);

// Where AdvanceTo stopped: t_stop, or earlier at a located zero crossing.
struct Advance {
  double t = 0.0;
  bool crossing = false;
};

// The interface every continuous solver offers to the simulator.
class ContinuousSolver {
 public:
  virtual ~ContinuousSolver() = default;
  // Starts (or restarts) the integration at t0 from x0.
  virtual void Reset(double t0, const double* x0) = 0;
  // The next Reset follows an event (a located zero crossing) that may
  // change the problem's time scale (a bounce): the solver estimates its
  // first step afresh rather than keep the one it had planned.
  virtual void ForgetStepSize() {}
  // Integrates from the current time to exactly t_stop and writes the state
  // into x; stops earlier at the first zero crossing of the system it
  // locates (then crossings() says which). Throws SolverError on failure,
  // or rethrows what the system threw.
  virtual Advance AdvanceTo(double t_stop, double* x) = 0;
  // After an Advance at a crossing: for each zero-crossing function of the
  // system, +1 it rose through zero, -1 it fell, 0 it did not cross.
  virtual const int* crossings() const = 0;
  virtual SolverStats stats() const = 0;
  // What the solver decided on its own (auto switching), for the user;
  // empty when nothing.
  virtual std::string notes() const { return std::string(); }
};

// A solver for `system` as configured (system must outlive it).
std::unique_ptr<ContinuousSolver> MakeSolver(const SolverConfig& config,
                                             OdeSystem& system);

}  // namespace blockflow
