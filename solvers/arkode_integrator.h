// A move-only owner of one ARKODE integrator (SUNDIALS 6.4): the variable
// step Runge-Kutta solvers of docs/solvers.md.
//
//   ode45    ERKStep, ARKODE_DORMAND_PRINCE_7_4_5: 7 stages, order 5,
//            embedded order 4, first same as last (6 new stages a step)
//   ode23    ERKStep, ARKODE_BOGACKI_SHAMPINE_4_2_3: 4 stages, order 3,
//            embedded order 2, first same as last (3 new stages a step)
//   ode78    ERKStep, ARKODE_FEHLBERG_13_7_8: 13 stages, order 8,
//            embedded order 7
//   ode23tb  ARKStep fully implicit, ARKODE_TRBDF2_3_3_2: the TR-BDF2
//            ESDIRK, 3 stages (the first explicit), order 2, embedded
//            order 3; ARKODE propagates the order-2 solution, as Simulink's
//            ode23tb does. Newton with a dense linear solver and a
//            difference-quotient Jacobian, or fixed point when
//            config.iteration says so.
//
// As CvodeIntegrator does, it owns the SUNDIALS context, the vectors, the
// matrix, the solvers and the ARKODE memory through unique_ptrs with
// deleters, released in reverse order of creation; every SUNDIALS return
// code is checked and a failure names the call. No exception crosses into
// C (solvers/sundials_support.h): the trampolines catch, a
// RecoverableRhsError makes ARKODE retry with a smaller step, anything else
// stops the step and is rethrown unchanged after ERKStepEvolve/ARKStepEvolve
// returns.
//
// ERKStep (SUNDIALS 6.4) cannot retry a step whose right-hand side failed
// recoverably: it gives up with ARK_UNREC_RHSFUNC_ERR. The integrator then
// does what CVODE and ARKStep do: it restarts from the last accepted step
// (kept by a post-step hook) with a quarter of the failed step, at most
// kMaxRecoverableRetries times in a row; each retry counts as a failed step.
//
// AdvanceTo(t) sets the stop time to t, so ARKODE never steps past a
// sample hit. The system's zero-crossing functions go to ARKODE's
// rootfinding (with their directions); AdvanceTo stops at a located root.
//
// A restart (Reset) is ERKStepReset/ARKStepReset: the memory, options,
// counters and step size stay (no initial-step estimate). Unless
// config.initial_step is given, the step ARKODE had planned next is set as
// the first step after the restart, which also starts its step controller
// afresh; ARKODE shortens it to the interval. An explicit restart costs the
// one evaluation of f(t0, x0) it cannot avoid (docs/solvers.md gives the
// measured figures).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blockflow/solvers/solver_config.h"
#include "blockflow/solvers/sundials_support.h"

namespace blockflow {

// ARKODE's Runge-Kutta methods: ode45, ode23, ode78, ode23tb.
bool IsArkode(SolverConfig::Type type);

class ArkodeIntegrator final : public ContinuousSolver {
 public:
  // config.type is one of ode45, ode23, ode78, ode23tb (else
  // std::invalid_argument).
  ArkodeIntegrator(OdeSystem& system, const SolverConfig& config);
  ~ArkodeIntegrator() override;
  ArkodeIntegrator(ArkodeIntegrator&&) noexcept;
  ArkodeIntegrator& operator=(ArkodeIntegrator&&) noexcept;

  void Reset(double t0, const double* x0) override;
  void ForgetStepSize() override { forget_step_ = true; }
  Advance AdvanceTo(double t_stop, double* x) override;
  const int* crossings() const override { return crossings_.data(); }
  SolverStats stats() const override;

  // As AdvanceTo, but takes at most max_steps steps (never more than
  // config.max_num_steps): when they do not reach t_stop (nor a crossing),
  // it returns the time reached, with the state there in x, and sets
  // *exhausted; AdvanceTo would have failed. For `auto`, which decides
  // from it whether the problem is stiff.
  Advance AdvanceWithin(double t_stop, double* x, long max_steps, bool* exhausted);

 private:
  struct MemoryDeleter {
    // ERKStep, else ARKStep. No default member initializer: with one, the
    // nested struct is not default-constructible where unique_ptr asks.
    bool explicit_method;
    void operator()(void* p) const;
  };

  static constexpr int kMaxRecoverableRetries = 10;
  // What the callbacks reach, and the last accepted ERK step.
  struct ArkCallback : sundials::Callback {
    double t_accepted = 0.0;
    sundials::VectorPtr y_accepted;
    double t_before = 0.0;  // the accepted step before that
    sundials::VectorPtr y_before;
  };
  // After each accepted ERK step: keeps (t, y) in the ArkCallback.
  static int KeepAcceptedStep(double t, _generic_N_Vector* y, void* data);

  void Check(int flag, const char* call) const;
  int WorstComponent();
  bool RetryAfterRecoverableError(int* retries);
  Advance Evolve(double t_stop, double* x, long max_steps, bool* exhausted);
  // Gives ARKODE the system's zero-crossing functions.
  void InitRoots(int num);
  // After an ERK root return at t_root: integrates again from the step
  // before it, with a first step that ends at the root, so that the state
  // at the root is not read off the middle of a long step's interpolant
  // (of degree <= 5, too coarse over ode78's steps). Returns ERKStepEvolve's
  // flag (a root return again, normally).
  int RefineRootState(double t_root, double t_stop, double* t_reached);

  // On the heap: C callbacks hold its address (sundials_support.h).
  std::unique_ptr<ArkCallback> callback_;
  SolverConfig config_;
  bool explicit_ = true;  // ERKStep; else ARKStep, fully implicit
  int n_ = 0;
  double t_ = 0.0;
  bool initialized_ = false;
  std::vector<int> root_directions_;
  bool forget_step_ = false;  // the next Reset estimates its first step
  bool stepped_ = false;  // a step was taken since the construction
  long restarts_ = 0;
  long crossings_found_ = 0;
  long max_steps_set_ = 0;  // what ARKODE's max_num_steps is now
  long retries_ = 0;        // ERK steps retried after a RecoverableRhsError
  std::vector<int> crossings_;
  sundials::ContextPtr sunctx_;
  sundials::VectorPtr y_;
  sundials::MatrixPtr matrix_;
  sundials::LinearSolverPtr linear_solver_;
  sundials::NonlinearSolverPtr nonlinear_solver_;
  std::unique_ptr<void, MemoryDeleter> arkode_;
};

}  // namespace blockflow
