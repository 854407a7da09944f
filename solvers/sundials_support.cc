#include "blockflow/solvers/sundials_support.h"

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace blockflow::sundials {

void ContextDeleter::operator()(_SUNContext* p) const {
  SUNContext c = p;
  SUNContext_Free(&c);
}
void VectorDeleter::operator()(_generic_N_Vector* p) const { N_VDestroy(p); }
void MatrixDeleter::operator()(_generic_SUNMatrix* p) const { SUNMatDestroy(p); }
void LinearSolverDeleter::operator()(_generic_SUNLinearSolver* p) const { SUNLinSolFree(p); }
void NonlinearSolverDeleter::operator()(_generic_SUNNonlinearSolver* p) const {
  SUNNonlinSolFree(p);
}

ContextPtr MakeContext() {
  SUNContext ctx = nullptr;
  if (const int flag = SUNContext_Create(nullptr, &ctx); flag < 0 || !ctx)
    throw SolverError(0.0, "SUNContext_Create failed (flag " + std::to_string(flag) + ")");
  return ContextPtr(ctx);
}

VectorPtr MakeVector(int n, _SUNContext* context) {
  VectorPtr v(N_VNew_Serial(n, context));
  if (!v) throw SolverError(0.0, "N_VNew_Serial failed");
  N_VConst(0.0, v.get());
  return v;
}

std::string FlagName(char* (*name_of)(long int), int flag) {
  char* name = name_of(flag);
  std::string out = name ? name : "unknown flag " + std::to_string(flag);
  std::free(name);
  return out;
}

int Rhs(double t, _generic_N_Vector* y, _generic_N_Vector* ydot, void* data) {
  auto* cb = static_cast<Callback*>(data);
  if (cb->fatal) return -1;
  try {
    cb->system->CalcRhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  } catch (const RecoverableRhsError&) {
    cb->error = std::current_exception();
    return 1;
  } catch (...) {
    cb->error = std::current_exception();
    cb->fatal = true;
    return -1;
  }
}

int Roots(double t, _generic_N_Vector* y, double* g, void* data) {
  auto* cb = static_cast<Callback*>(data);
  if (cb->fatal) return -1;
  try {
    cb->system->CalcZeroCrossings(t, N_VGetArrayPointer(y), g);
    return 0;
  } catch (...) {
    cb->error = std::current_exception();
    cb->fatal = true;
    return -1;
  }
}

void ErrorHandler(int code, const char*, const char* function, char* msg, void* data) {
  if (code >= 0) return;  // warnings are not failures
  auto* cb = static_cast<Callback*>(data);
  cb->last_message = std::string(function) + ": " + msg;
}

void ThrowCallFailed(double t, const char* call, const std::string& flag_name,
                     const Callback& callback) {
  std::ostringstream os;
  os << call << " failed (" << flag_name << ")";
  if (!callback.last_message.empty()) os << ": " << callback.last_message;
  throw SolverError(t, os.str());
}

void ThrowStepFailed(double t, const char* call, const std::string& flag_name, bool rhs_failed,
                     Callback& callback, int worst_component) {
  // What the system threw comes out unchanged, whatever flag the solver
  // made of it (RHSFUNC_FAIL with Newton, CONV_FAILURE with fixed point).
  if (callback.error && (callback.fatal || rhs_failed)) {
    std::exception_ptr e = callback.error;
    callback.error = nullptr;
    std::rethrow_exception(e);
  }
  std::ostringstream os;
  os << call << " failed (" << flag_name << ")";
  if (!callback.last_message.empty()) os << ": " << callback.last_message;
  if (callback.error) {
    try {
      std::rethrow_exception(callback.error);
    } catch (const std::exception& e) {
      os << "; last right-hand-side error: " << e.what();
    }
  }
  throw SolverError(t, os.str(), worst_component);
}

int WorstComponent(const double* local_errors, const double* weights, int n) {
  int worst = -1;
  double largest = -1.0;
  for (int i = 0; i < n; ++i) {
    double v = std::fabs(local_errors[i] * weights[i]);
    if (std::isnan(v)) v = INFINITY;
    if (v > largest) {
      largest = v;
      worst = i;
    }
  }
  return worst;
}

}  // namespace blockflow::sundials
