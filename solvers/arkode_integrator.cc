#include "blockflow/solvers/arkode_integrator.h"

#include "blockflow/solvers/fast_serial_vector.h"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <stdexcept>

namespace blockflow {

namespace {

// ERKStep's and ARKStep's flag names are ARKODE's, one table.
std::string FlagName(int flag) { return sundials::FlagName(&ARKStepGetReturnFlagName, flag); }

ARKODE_ERKTableID ExplicitTable(SolverConfig::Type type) {
  using T = SolverConfig::Type;
  switch (type) {
    case T::kOde45: return ARKODE_DORMAND_PRINCE_7_4_5;
    case T::kOde23: return ARKODE_BOGACKI_SHAMPINE_4_2_3;
    case T::kOde78: return ARKODE_FEHLBERG_13_7_8;
    default: return ARKODE_ERK_NONE;
  }
}

}  // namespace

bool IsArkode(SolverConfig::Type type) {
  using T = SolverConfig::Type;
  return type == T::kOde45 || type == T::kOde23 || type == T::kOde78 || type == T::kOde23tb;
}

void ArkodeIntegrator::MemoryDeleter::operator()(void* p) const {
  void* m = p;
  if (explicit_method)
    ERKStepFree(&m);
  else
    ARKStepFree(&m);
}

ArkodeIntegrator::ArkodeIntegrator(OdeSystem& system, const SolverConfig& config)
    : callback_(std::make_unique<ArkCallback>()), config_(config), n_(system.size()) {
  const ARKODE_ERKTableID erk_table = ExplicitTable(config.type);
  explicit_ = erk_table != ARKODE_ERK_NONE;
  if (!IsArkode(config.type))
    throw std::invalid_argument("ArkodeIntegrator: not an ARKODE solver type");
  callback_->system = &system;
  sunctx_ = sundials::MakeContext();
  SUNContext ctx = sunctx_.get();
  y_ = sundials::MakeVector(n_, ctx);
  // Our compiled kernels for the serial vector's operations, fused ones
  // included (solvers/fast_serial_vector.h): Debian's library is built
  // without optimisation, and ARKODE's explicit methods spend much of their
  // time in its loops. ARKODE clones its vectors from this one, so they all
  // have them.
  sundials::UseFastSerialOps(y_.get());
  // ERKStep calls the system as the explicit right-hand side; ARKStep with
  // no explicit part and the system as the implicit one is fully implicit.
  void* mem = explicit_ ? ERKStepCreate(&sundials::Rhs, 0.0, y_.get(), ctx)
                        : ARKStepCreate(nullptr, &sundials::Rhs, 0.0, y_.get(), ctx);
  arkode_ = std::unique_ptr<void, MemoryDeleter>(mem, MemoryDeleter{explicit_});
  if (!arkode_) throw SolverError(0.0, explicit_ ? "ERKStepCreate failed" : "ARKStepCreate failed");
  const long max_steps = config.max_num_steps;
  max_steps_set_ = max_steps;
  // user_data is the Callback the trampolines expect.
  sundials::Callback* user_data = callback_.get();
  if (explicit_) {
    Check(ERKStepSetErrHandlerFn(mem, &sundials::ErrorHandler, user_data),
          "ERKStepSetErrHandlerFn");
    Check(ERKStepSetUserData(mem, user_data), "ERKStepSetUserData");
    callback_->y_accepted = sundials::MakeVector(n_, ctx);
    callback_->y_before = sundials::MakeVector(n_, ctx);
    sundials::UseFastSerialOps(callback_->y_accepted.get());
    sundials::UseFastSerialOps(callback_->y_before.get());
    Check(ERKStepSetPostprocessStepFn(mem, &ArkodeIntegrator::KeepAcceptedStep),
          "ERKStepSetPostprocessStepFn");
    Check(ERKStepSetTableNum(mem, erk_table), "ERKStepSetTableNum");
    Check(ERKStepSStolerances(mem, config.rtol, config.atol), "ERKStepSStolerances");
    Check(ERKStepSetMaxNumSteps(mem, max_steps), "ERKStepSetMaxNumSteps");
    if (config.max_step > 0.0) Check(ERKStepSetMaxStep(mem, config.max_step), "ERKStepSetMaxStep");
    if (config.initial_step > 0.0)
      Check(ERKStepSetInitStep(mem, config.initial_step), "ERKStepSetInitStep");
  } else {
    Check(ARKStepSetErrHandlerFn(mem, &sundials::ErrorHandler, user_data),
          "ARKStepSetErrHandlerFn");
    Check(ARKStepSetUserData(mem, user_data), "ARKStepSetUserData");
    Check(ARKStepSetTableNum(mem, ARKODE_TRBDF2_3_3_2, ARKODE_ERK_NONE), "ARKStepSetTableNum");
    Check(ARKStepSStolerances(mem, config.rtol, config.atol), "ARKStepSStolerances");
    Check(ARKStepSetMaxNumSteps(mem, max_steps), "ARKStepSetMaxNumSteps");
    if (config.max_step > 0.0) Check(ARKStepSetMaxStep(mem, config.max_step), "ARKStepSetMaxStep");
    if (config.initial_step > 0.0)
      Check(ARKStepSetInitStep(mem, config.initial_step), "ARKStepSetInitStep");
    if (config.iteration == SolverConfig::Iteration::kNewton) {
      matrix_.reset(SUNDenseMatrix(n_, n_, ctx));
      if (!matrix_) throw SolverError(0.0, "SUNDenseMatrix failed");
      linear_solver_.reset(SUNLinSol_Dense(y_.get(), matrix_.get(), ctx));
      if (!linear_solver_) throw SolverError(0.0, "SUNLinSol_Dense failed");
      Check(ARKStepSetLinearSolver(mem, linear_solver_.get(), matrix_.get()),
            "ARKStepSetLinearSolver");
    } else {
      nonlinear_solver_.reset(SUNNonlinSol_FixedPoint(y_.get(), 0, ctx));
      if (!nonlinear_solver_) throw SolverError(0.0, "SUNNonlinSol_FixedPoint failed");
      Check(ARKStepSetNonlinearSolver(mem, nonlinear_solver_.get()), "ARKStepSetNonlinearSolver");
    }
  }
  if (const int nz = system.num_zero_crossings(); nz > 0) {
    if (const int* dirs = system.zero_crossing_directions()) root_directions_.assign(dirs, dirs + nz);
    InitRoots(nz);
    crossings_.assign(nz, 0);
  }
}

// Members are destroyed in reverse order of declaration: ARKODE memory
// first, then the solvers, the matrix, the vector and the context last.
ArkodeIntegrator::~ArkodeIntegrator() = default;
ArkodeIntegrator::ArkodeIntegrator(ArkodeIntegrator&&) noexcept = default;
ArkodeIntegrator& ArkodeIntegrator::operator=(ArkodeIntegrator&&) noexcept = default;

void ArkodeIntegrator::InitRoots(int nz) {
  void* mem = arkode_.get();
  Check(explicit_ ? ERKStepRootInit(mem, nz, nz > 0 ? &sundials::Roots : nullptr)
                  : ARKStepRootInit(mem, nz, nz > 0 ? &sundials::Roots : nullptr),
        explicit_ ? "ERKStepRootInit" : "ARKStepRootInit");
  if (nz == 0) return;
  if (!root_directions_.empty())
    Check(explicit_ ? ERKStepSetRootDirection(mem, root_directions_.data())
                    : ARKStepSetRootDirection(mem, root_directions_.data()),
          explicit_ ? "ERKStepSetRootDirection" : "ARKStepSetRootDirection");
  // A function that is zero where the run starts is expected (a block
  // that just switched), not worth a warning.
  Check(explicit_ ? ERKStepSetNoInactiveRootWarn(mem) : ARKStepSetNoInactiveRootWarn(mem),
        explicit_ ? "ERKStepSetNoInactiveRootWarn" : "ARKStepSetNoInactiveRootWarn");
}

int ArkodeIntegrator::RefineRootState(double t_root, double t_stop, double* t_reached) {
  void* mem = arkode_.get();
  const double t_before = callback_->t_before;
  if (!(t_before < t_root)) return ARK_ROOT_RETURN;  // the step started at the root
  // Again from the step before the root, with a first step that ends at
  // it: the root is found again at the end of a step, where the
  // interpolant agrees with the step's solution.
  Check(ERKStepSetInitStep(mem, t_root - t_before), "ERKStepSetInitStep");
  Check(ERKStepReset(mem, t_before, callback_->y_before.get()), "ERKStepReset");
  Check(ERKStepSetStopTime(mem, t_stop), "ERKStepSetStopTime");
  return ERKStepEvolve(mem, t_stop, y_.get(), t_reached, ARK_NORMAL);
}

void ArkodeIntegrator::Check(int flag, const char* call) const {
  static const sundials::Callback kMovedFrom;
  if (flag < 0)
    sundials::ThrowCallFailed(t_, call, FlagName(flag), callback_ ? *callback_ : kMovedFrom);
}

int ArkodeIntegrator::KeepAcceptedStep(double t, _generic_N_Vector* y, void* data) {
  auto* cb = static_cast<ArkCallback*>(static_cast<sundials::Callback*>(data));
  std::swap(cb->y_before, cb->y_accepted);
  cb->t_before = cb->t_accepted;
  cb->t_accepted = t;
  N_VScale(1.0, y, cb->y_accepted.get());
  return 0;
}

bool ArkodeIntegrator::RetryAfterRecoverableError(int* retries) {
  if (!explicit_ || !callback_->error || callback_->fatal || *retries >= kMaxRecoverableRetries)
    return false;
  void* mem = arkode_.get();
  double h_failed = 0.0;
  Check(ERKStepGetCurrentStep(mem, &h_failed), "ERKStepGetCurrentStep");
  // From the last accepted step (or the start of the interval, when the
  // first step failed: Reset and each Evolve keep it too).
  Check(ERKStepSetInitStep(mem, 0.25 * h_failed), "ERKStepSetInitStep");
  Check(ERKStepReset(mem, callback_->t_accepted, callback_->y_accepted.get()), "ERKStepReset");
  t_ = callback_->t_accepted;
  callback_->Clear();
  ++*retries;
  ++retries_;
  return true;
}

void ArkodeIntegrator::Reset(double t0, const double* x0) {
  void* mem = arkode_.get();
  t_ = t0;
  double* y = N_VGetArrayPointer(y_.get());
  for (int i = 0; i < n_; ++i) y[i] = x0[i];
  // The step ARKODE had planned next is the first after the restart: its
  // error controller chose it for this problem at this tolerance, and a
  // held input that changed does not change that scale. ARKODE cuts it to
  // the interval (the stop time) and rejects it if it is too long, which
  // costs one step. Measured (tests/solvers/arkode_test.cc): ode45 and
  // ode78 cost 1 evaluation a restart either way, ode23 fewer with it
  // than without restarts at all, ode23tb 0.77 instead of 2.57.
  if (forget_step_) {
    // After an event: the step is estimated again (0 asks ARKODE to), or
    // is the user's initial_step.
    Check(explicit_ ? ERKStepSetInitStep(mem, config_.initial_step) : ARKStepSetInitStep(mem, config_.initial_step),
          explicit_ ? "ERKStepSetInitStep" : "ARKStepSetInitStep");
    forget_step_ = false;
  } else if (stepped_ && config_.initial_step == 0.0) {
    double h_next = 0.0;
    Check(explicit_ ? ERKStepGetCurrentStep(mem, &h_next) : ARKStepGetCurrentStep(mem, &h_next),
          explicit_ ? "ERKStepGetCurrentStep" : "ARKStepGetCurrentStep");
    if (config_.max_step > 0.0 && h_next > config_.max_step) h_next = config_.max_step;
    if (h_next > 0.0)
      Check(explicit_ ? ERKStepSetInitStep(mem, h_next) : ARKStepSetInitStep(mem, h_next),
            explicit_ ? "ERKStepSetInitStep" : "ARKStepSetInitStep");
  }
  Check(explicit_ ? ERKStepReset(mem, t0, y_.get()) : ARKStepReset(mem, t0, y_.get()),
        explicit_ ? "ERKStepReset" : "ARKStepReset");
  if (explicit_) {
    callback_->t_accepted = callback_->t_before = t0;
    N_VScale(1.0, y_.get(), callback_->y_accepted.get());
    N_VScale(1.0, y_.get(), callback_->y_before.get());
  }
  callback_->Clear();
  initialized_ = true;
  ++restarts_;
}

int ArkodeIntegrator::WorstComponent() {
  // Only on the way to a SolverError, so the two vectors are made here.
  sundials::VectorPtr ele(N_VClone(y_.get()));
  sundials::VectorPtr ewt(N_VClone(y_.get()));
  void* mem = arkode_.get();
  if (!ele || !ewt) return -1;
  const int e = explicit_ ? ERKStepGetEstLocalErrors(mem, ele.get())
                          : ARKStepGetEstLocalErrors(mem, ele.get());
  const int w = explicit_ ? ERKStepGetErrWeights(mem, ewt.get())
                          : ARKStepGetErrWeights(mem, ewt.get());
  if (e < 0 || w < 0) return -1;
  return sundials::WorstComponent(N_VGetArrayPointer(ele.get()), N_VGetArrayPointer(ewt.get()), n_);
}

Advance ArkodeIntegrator::AdvanceTo(double t_stop, double* x) {
  return Evolve(t_stop, x, config_.max_num_steps, nullptr);
}

Advance ArkodeIntegrator::AdvanceWithin(double t_stop, double* x, long max_steps,
                                        bool* exhausted) {
  *exhausted = false;
  return Evolve(t_stop, x, std::min(max_steps, config_.max_num_steps), exhausted);
}

Advance ArkodeIntegrator::Evolve(double t_stop, double* x, long max_steps, bool* exhausted) {
  if (!initialized_) throw SolverError(t_, "ArkodeIntegrator::AdvanceTo before Reset");
  void* mem = arkode_.get();
  if (max_steps != max_steps_set_) {
    Check(explicit_ ? ERKStepSetMaxNumSteps(mem, max_steps) : ARKStepSetMaxNumSteps(mem, max_steps),
          explicit_ ? "ERKStepSetMaxNumSteps" : "ARKStepSetMaxNumSteps");
    max_steps_set_ = max_steps;
  }
  // ARKODE forgets the stop time once it reaches it: set it every call.
  Check(explicit_ ? ERKStepSetStopTime(mem, t_stop) : ARKStepSetStopTime(mem, t_stop),
        explicit_ ? "ERKStepSetStopTime" : "ARKStepSetStopTime");
  double t_reached = t_;
  callback_->Clear();
  int flag = 0;
  int retries = 0;
  do {
    flag = explicit_ ? ERKStepEvolve(mem, t_stop, y_.get(), &t_reached, ARK_NORMAL)
                     : ARKStepEvolve(mem, t_stop, y_.get(), &t_reached, ARK_NORMAL);
  } while (flag == ARK_UNREC_RHSFUNC_ERR && RetryAfterRecoverableError(&retries));
  if (flag == ARK_ROOT_RETURN && explicit_) flag = RefineRootState(t_reached, t_stop, &t_reached);
  stepped_ = true;
  const double* y = N_VGetArrayPointer(y_.get());
  if (flag == ARK_TOO_MUCH_WORK && exhausted) {
    // ARKODE leaves its last step's solution in y_ and time in t_reached.
    *exhausted = true;
    t_ = t_reached;
    for (int i = 0; i < n_; ++i) x[i] = y[i];
    return {t_reached, false};
  }
  if (flag < 0) {
    // ERKStep's current time is that of the step it failed in; the time
    // the solution stands at is the last accepted step's.
    double t_now = t_reached;
    if (explicit_)
      t_now = callback_->t_accepted;
    else
      ARKStepGetCurrentTime(mem, &t_now);
    t_ = t_now;
    // What the system threw comes out unchanged when it was not a
    // RecoverableRhsError (the trampolines marked it fatal); a recoverable
    // one that ARKODE gave up on is a SolverError, as with CVODE.
    sundials::ThrowStepFailed(t_now, explicit_ ? "ERKStepEvolve" : "ARKStepEvolve",
                              FlagName(flag), /* rhs_failed = */ false, *callback_,
                              WorstComponent());
  }
  if (flag == ARK_ROOT_RETURN) {
    Check(explicit_ ? ERKStepGetRootInfo(mem, crossings_.data())
                    : ARKStepGetRootInfo(mem, crossings_.data()),
          explicit_ ? "ERKStepGetRootInfo" : "ARKStepGetRootInfo");
    for (int i = 0; i < n_; ++i) x[i] = y[i];
    t_ = t_reached;
    ++crossings_found_;
    return {t_reached, true};
  }
  for (int i = 0; i < n_; ++i) x[i] = y[i];
  t_ = t_stop;
  return {t_stop, false};
}

SolverStats ArkodeIntegrator::stats() const {
  // ERKStepReset and ARKStepReset keep ARKODE's counters: they cover the
  // whole run.
  SolverStats s;
  void* mem = arkode_.get();
  long v = 0;
  if (explicit_) {
    if (ERKStepGetNumSteps(mem, &v) >= 0) s.steps = v;
    if (ERKStepGetNumRhsEvals(mem, &v) >= 0) s.rhs_evaluations = v;
    if (ERKStepGetNumErrTestFails(mem, &v) >= 0) s.failed_steps = v;
  } else {
    long fe = 0, fi = 0;
    if (ARKStepGetNumSteps(mem, &v) >= 0) s.steps = v;
    if (ARKStepGetNumRhsEvals(mem, &fe, &fi) >= 0) s.rhs_evaluations = fe + fi;
    if (ARKStepGetNumErrTestFails(mem, &v) >= 0) s.failed_steps = v;
    // Steps whose stage equations did not converge (each retried smaller).
    if (ARKStepGetNumStepSolveFails(mem, &v) >= 0) s.failed_steps += v;
    if (linear_solver_) {
      if (ARKStepGetNumLinRhsEvals(mem, &v) >= 0) s.rhs_evaluations += v;
      if (ARKStepGetNumJacEvals(mem, &v) >= 0) s.jacobian_evaluations = v;
    }
  }
  s.failed_steps += retries_;
  s.restarts = restarts_;
  s.zero_crossings = crossings_found_;
  return s;
}

}  // namespace blockflow
