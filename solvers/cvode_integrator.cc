#include "blockflow/solvers/cvode_integrator.h"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

namespace blockflow {

namespace {
std::string FlagName(int flag) { return sundials::FlagName(&CVodeGetReturnFlagName, flag); }
}  // namespace

void CvodeIntegrator::MemoryDeleter::operator()(void* p) const {
  void* m = p;
  CVodeFree(&m);
}

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, const SolverConfig& config)
    : callback_(std::make_unique<sundials::Callback>()), config_(config), n_(system.size()) {
  callback_->system = &system;
  sunctx_ = sundials::MakeContext();
  SUNContext ctx = sunctx_.get();
  y_ = sundials::MakeVector(n_, ctx);
  const bool adams = config.type == SolverConfig::Type::kOde113 ||
                     (config.type == SolverConfig::Type::kCvode &&
                      config.method == SolverConfig::Method::kAdams);
  cvode_.reset(CVodeCreate(adams ? CV_ADAMS : CV_BDF, ctx));
  if (!cvode_) throw SolverError(0.0, "CVodeCreate failed");
  void* mem = cvode_.get();
  Check(CVodeSetErrHandlerFn(mem, &sundials::ErrorHandler, callback_.get()),
        "CVodeSetErrHandlerFn");
  Check(CVodeInit(mem, &sundials::Rhs, 0.0, y_.get()),
        "CVodeInit");
  Check(CVodeSetUserData(mem, callback_.get()), "CVodeSetUserData");
  Check(CVodeSStolerances(mem, config.rtol, config.atol), "CVodeSStolerances");
  Check(CVodeSetMaxNumSteps(mem, config.max_num_steps), "CVodeSetMaxNumSteps");
  if (config.max_step > 0.0) Check(CVodeSetMaxStep(mem, config.max_step), "CVodeSetMaxStep");
  if (config.initial_step > 0.0) Check(CVodeSetInitStep(mem, config.initial_step), "CVodeSetInitStep");
  if (const int nz = system.num_zero_crossings(); nz > 0) {
    Check(CVodeRootInit(mem, nz, &sundials::Roots), "CVodeRootInit");
    if (const int* dirs = system.zero_crossing_directions()) {
      std::vector<int> d(dirs, dirs + nz);
      Check(CVodeSetRootDirection(mem, d.data()), "CVodeSetRootDirection");
    }
    // A function that is zero where the run starts is expected (a block
    // that just switched), not worth a warning.
    Check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
    crossings_.assign(nz, 0);
  }
  if (config.iteration == SolverConfig::Iteration::kNewton) {
    matrix_.reset(SUNDenseMatrix(n_, n_, ctx));
    if (!matrix_) throw SolverError(0.0, "SUNDenseMatrix failed");
    linear_solver_.reset(SUNLinSol_Dense(y_.get(), matrix_.get(), ctx));
    if (!linear_solver_) throw SolverError(0.0, "SUNLinSol_Dense failed");
    Check(CVodeSetLinearSolver(mem, linear_solver_.get(), matrix_.get()),
          "CVodeSetLinearSolver");
  } else {
    nonlinear_solver_.reset(SUNNonlinSol_FixedPoint(y_.get(), 0, ctx));
    if (!nonlinear_solver_) throw SolverError(0.0, "SUNNonlinSol_FixedPoint failed");
    Check(CVodeSetNonlinearSolver(mem, nonlinear_solver_.get()), "CVodeSetNonlinearSolver");
  }
}

// Members are destroyed in reverse order of declaration: CVODE memory first,
// then the solvers, the matrix, the vector and the SUNDIALS context last.
CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

void CvodeIntegrator::Check(int flag, const char* call) const {
  static const sundials::Callback kMovedFrom;
  if (flag < 0)
    sundials::ThrowCallFailed(t_, call, FlagName(flag), callback_ ? *callback_ : kMovedFrom);
}

void CvodeIntegrator::Reset(double t0, const double* x0) {
  t_ = t0;
  double* y = N_VGetArrayPointer(y_.get());
  for (int i = 0; i < n_; ++i) y[i] = x0[i];
  if (initialized_) {
    SolverStats since = Counters();
    before_restart_.steps += since.steps;
    before_restart_.rhs_evaluations += since.rhs_evaluations;
    before_restart_.jacobian_evaluations += since.jacobian_evaluations;
    before_restart_.failed_steps += since.failed_steps;
  }
  Check(CVodeReInit(cvode_.get(), t0, y_.get()), "CVodeReInit");
  callback_->error = nullptr;
  callback_->fatal = false;
  initialized_ = true;
  ++restarts_;
}

int CvodeIntegrator::WorstComponent() const {
  // Only on the way to a SolverError, so the two vectors are made here.
  sundials::VectorPtr ele(N_VClone(y_.get()));
  sundials::VectorPtr ewt(N_VClone(y_.get()));
  if (!ele || !ewt || CVodeGetEstLocalErrors(cvode_.get(), ele.get()) < 0 ||
      CVodeGetErrWeights(cvode_.get(), ewt.get()) < 0)
    return -1;
  return sundials::WorstComponent(N_VGetArrayPointer(ele.get()), N_VGetArrayPointer(ewt.get()), n_);
}

Advance CvodeIntegrator::AdvanceTo(double t_stop, double* x) {
  if (!initialized_) throw SolverError(t_, "CvodeIntegrator::AdvanceTo before Reset");
  void* mem = cvode_.get();
  Check(CVodeSetStopTime(mem, t_stop), "CVodeSetStopTime");
  double t_reached = t_;
  callback_->Clear();
  int flag = CVode(mem, t_stop, y_.get(), &t_reached, CV_NORMAL);
  if (flag < 0) {
    CVodeGetCurrentTime(mem, &t_reached);
    t_ = t_reached;
    sundials::ThrowStepFailed(t_reached, "CVode", FlagName(flag),
                              flag == CV_RHSFUNC_FAIL || flag == CV_RTFUNC_FAIL, *callback_,
                              WorstComponent());
  }
  const double* y = N_VGetArrayPointer(y_.get());
  for (int i = 0; i < n_; ++i) x[i] = y[i];
  if (flag == CV_ROOT_RETURN) {
    Check(CVodeGetRootInfo(mem, crossings_.data()), "CVodeGetRootInfo");
    t_ = t_reached;
    ++crossings_found_;
    return {t_reached, true};
  }
  t_ = t_stop;
  return {t_stop, false};
}

SolverStats CvodeIntegrator::stats() const {
  SolverStats s = Counters();
  s.steps += before_restart_.steps;
  s.rhs_evaluations += before_restart_.rhs_evaluations;
  s.jacobian_evaluations += before_restart_.jacobian_evaluations;
  s.failed_steps += before_restart_.failed_steps;
  s.restarts = restarts_;
  s.zero_crossings = crossings_found_;
  return s;
}

SolverStats CvodeIntegrator::Counters() const {
  SolverStats s;
  void* mem = cvode_.get();
  long v = 0;
  if (CVodeGetNumSteps(mem, &v) >= 0) s.steps = v;
  if (CVodeGetNumRhsEvals(mem, &v) >= 0) s.rhs_evaluations = v;
  if (CVodeGetNumErrTestFails(mem, &v) >= 0) s.failed_steps = v;
  if (CVodeGetNumNonlinSolvConvFails(mem, &v) >= 0) s.failed_steps += v;
  if (linear_solver_) {
    long fe = 0;
    if (CVodeGetNumLinRhsEvals(mem, &fe) >= 0) s.rhs_evaluations += fe;
    if (CVodeGetNumJacEvals(mem, &v) >= 0) s.jacobian_evaluations = v;
  }
  return s;
}

}  // namespace blockflow
