// What the owners of CVODE (cvode_integrator.h) and ARKODE
// (arkode_integrator.h) share: the deleters of the SUNDIALS objects they
// hold, the state their C callbacks reach through user_data, the
// right-hand-side and root trampolines, and the error that a failed call
// of either solver becomes.
//
// No exception crosses into C. The trampolines catch what the system
// throws, keep it in the Callback, and return 1 for a RecoverableRhsError
// (the solver retries with a smaller step) or -1 for anything else, after
// which they keep returning -1 without calling the system again: SUNDIALS
// 6.4's fixed-point solver reports a failed right-hand side as a
// convergence failure, and the solver would otherwise retry smaller steps.
//
// Like the integrators' headers, this one names SUNDIALS' types by their
// forward declarations only, so that an installed blockflow header does not
// need SUNDIALS' headers.
#pragma once

#include <exception>
#include <memory>
#include <string>

#include "blockflow/solvers/ode_system.h"

struct _generic_N_Vector;
struct _generic_SUNMatrix;
struct _generic_SUNLinearSolver;
struct _generic_SUNNonlinearSolver;
struct _SUNContext;

namespace blockflow::sundials {

struct ContextDeleter { void operator()(_SUNContext* p) const; };
struct VectorDeleter { void operator()(_generic_N_Vector* p) const; };
struct MatrixDeleter { void operator()(_generic_SUNMatrix* p) const; };
struct LinearSolverDeleter { void operator()(_generic_SUNLinearSolver* p) const; };
struct NonlinearSolverDeleter { void operator()(_generic_SUNNonlinearSolver* p) const; };

using ContextPtr = std::unique_ptr<_SUNContext, ContextDeleter>;
using VectorPtr = std::unique_ptr<_generic_N_Vector, VectorDeleter>;
using MatrixPtr = std::unique_ptr<_generic_SUNMatrix, MatrixDeleter>;
using LinearSolverPtr = std::unique_ptr<_generic_SUNLinearSolver, LinearSolverDeleter>;
using NonlinearSolverPtr = std::unique_ptr<_generic_SUNNonlinearSolver, NonlinearSolverDeleter>;

// A new SUNDIALS context, and a serial vector of n zeros in it; both throw
// SolverError when SUNDIALS cannot make them.
ContextPtr MakeContext();
VectorPtr MakeVector(int n, _SUNContext* context);

// The state the C callbacks reach through user_data. The integrator keeps
// it on the heap so that its address survives a move of the integrator.
struct Callback {
  OdeSystem* system = nullptr;
  std::exception_ptr error;
  bool fatal = false;  // `error` is not recoverable: stop evaluating
  std::string last_message;

  // Before each call into the solver: nothing failed yet.
  void Clear() {
    error = nullptr;
    fatal = false;
    last_message.clear();
  }
};

// The trampolines, with the signatures of CVRhsFn/ARKRhsFn and
// CVRootFn/ARKRootFn; `data` is a Callback.
int Rhs(double t, _generic_N_Vector* y, _generic_N_Vector* ydot, void* data);
int Roots(double t, _generic_N_Vector* y, double* g, void* data);
// The error handler (CVErrHandlerFn/ARKErrHandlerFn): keeps the message of
// an error (not of a warning) in the Callback, for the SolverError.
void ErrorHandler(int code, const char* module, const char* function, char* msg, void* data);

// A return flag's name ("CV_TOO_MUCH_WORK", "ARK_ROOT_RETURN") by the
// solver's own function (CVodeGetReturnFlagName, ARKStepGetReturnFlagName),
// whose string is allocated with malloc and freed here.
std::string FlagName(char* (*name_of)(long int), int flag);

// A SUNDIALS call that returned `flag` < 0, before any step was taken:
// "CALL failed (FLAG_NAME): last message".
[[noreturn]] void ThrowCallFailed(double t, const char* call, const std::string& flag_name,
                                  const Callback& callback);

// After the solver's step call (`call`, "CVode" or "ERKStepEvolve") failed
// with `flag` at t. What the system threw comes out unchanged when it
// caused the failure (it was fatal, or the solver gave up on the
// right-hand side or the root function: `rhs_failed`); otherwise a
// SolverError "CALL failed (FLAG_NAME): message; last right-hand-side
// error: ..." naming `worst_component`.
[[noreturn]] void ThrowStepFailed(double t, const char* call, const std::string& flag_name,
                                  bool rhs_failed, Callback& callback, int worst_component);

// The index of the largest |local error x weight| (NaN counts as
// infinite), the component a failure is blamed on; -1 when n == 0.
int WorstComponent(const double* local_errors, const double* weights, int n);

}  // namespace blockflow::sundials
