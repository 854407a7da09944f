// A move-only owner of one CVODE integrator (SUNDIALS 6.4).
//
// It owns the SUNDIALS context, the state vector, the dense matrix, the
// linear and nonlinear solvers and the CVODE memory, each through a
// unique_ptr whose deleter calls the matching SUNDIALS free function; they
// are released in reverse order of creation. Every SUNDIALS return code is
// checked, and a failure names the call.
//
// No exception crosses into C: the right-hand-side trampoline catches what
// the system throws, keeps it, and returns -1 (or 1 for a
// RecoverableRhsError, so that CVODE retries with a smaller step); the
// integrator rethrows it after CVode() returns. After an error that is not
// recoverable the trampoline keeps returning -1 without calling the system
// again: SUNDIALS 6.4's fixed-point solver reports a failed right-hand side
// as a convergence failure, and CVODE would otherwise retry smaller steps.
//
// AdvanceTo(t) sets the stop time to t, so CVODE never steps past a sample
// hit. Reset() re-initialises with CVodeReInit; memory is allocated once.
// The system's zero-crossing functions go to CVODE's rootfinding
// (CVodeRootInit, with their directions); AdvanceTo stops at a root.
#pragma once

#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "blockflow/solvers/solver_config.h"

struct _generic_N_Vector;
struct _generic_SUNMatrix;
struct _generic_SUNLinearSolver;
struct _generic_SUNNonlinearSolver;
struct _SUNContext;

namespace blockflow {

class CvodeIntegrator final : public ContinuousSolver {
 public:
  CvodeIntegrator(OdeSystem& system, const SolverConfig& config);
  ~CvodeIntegrator() override;
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;

  void Reset(double t0, const double* x0) override;
  Advance AdvanceTo(double t_stop, double* x) override;
  const int* crossings() const override { return crossings_.data(); }
  SolverStats stats() const override;

 private:
  struct ContextDeleter { void operator()(_SUNContext* p) const; };
  struct VectorDeleter { void operator()(_generic_N_Vector* p) const; };
  struct MatrixDeleter { void operator()(_generic_SUNMatrix* p) const; };
  struct LinearSolverDeleter { void operator()(_generic_SUNLinearSolver* p) const; };
  struct NonlinearSolverDeleter { void operator()(_generic_SUNNonlinearSolver* p) const; };
  struct MemoryDeleter { void operator()(void* p) const; };

  // The state CVODE's C callbacks reach through user_data. It lives on the
  // heap so that its address survives a move of the integrator.
  struct Callback {
    OdeSystem* system = nullptr;
    std::exception_ptr error;
    bool fatal = false;  // `error` is not recoverable: stop evaluating
    std::string last_message;
  };
  static int Rhs(double t, _generic_N_Vector* y, _generic_N_Vector* ydot, void* data);
  static int Roots(double t, _generic_N_Vector* y, double* g, void* data);
  static void ErrorHandler(int code, const char* module, const char* function,
                           char* msg, void* data);
  void Check(int flag, const char* call) const;
  int WorstComponent() const;

  std::unique_ptr<Callback> callback_;
  SolverConfig config_;
  int n_ = 0;
  double t_ = 0.0;
  bool initialized_ = false;
  long restarts_ = 0;
  long crossings_found_ = 0;
  std::vector<int> crossings_;
  SolverStats before_restart_;  // CVODE's counters restart at CVodeReInit
  SolverStats Counters() const;  // CVODE's counters since the last restart
  std::unique_ptr<_SUNContext, ContextDeleter> sunctx_;
  std::unique_ptr<_generic_N_Vector, VectorDeleter> y_;
  std::unique_ptr<_generic_SUNMatrix, MatrixDeleter> matrix_;
  std::unique_ptr<_generic_SUNLinearSolver, LinearSolverDeleter> linear_solver_;
  std::unique_ptr<_generic_SUNNonlinearSolver, NonlinearSolverDeleter> nonlinear_solver_;
  std::unique_ptr<void, MemoryDeleter> cvode_;
};

}  // namespace blockflow
