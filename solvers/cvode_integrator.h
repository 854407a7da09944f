// A move-only owner of one CVODE integrator (SUNDIALS 6.4).
//
// It owns the SUNDIALS context, the state vector, the dense matrix, the
// linear and nonlinear solvers and the CVODE memory, each through a
// unique_ptr whose deleter calls the matching SUNDIALS free function; they
// are released in reverse order of creation. Every SUNDIALS return code is
// checked, and a failure names the call.
//
// No exception crosses into C: the right-hand-side trampoline
// (solvers/sundials_support.h, shared with ARKODE) catches what the system
// throws, keeps it, and returns -1 (or 1 for a RecoverableRhsError, so that
// CVODE retries with a smaller step); the integrator rethrows it after
// CVode() returns. After an error that is not recoverable the trampoline
// keeps returning -1 without calling the system again.
//
// AdvanceTo(t) sets the stop time to t, so CVODE never steps past a sample
// hit. Reset() re-initialises with CVodeReInit; memory is allocated once.
// The system's zero-crossing functions go to CVODE's rootfinding
// (CVodeRootInit, with their directions); AdvanceTo stops at a root.
#pragma once

#include <memory>
#include <vector>

#include "blockflow/solvers/solver_config.h"
#include "blockflow/solvers/sundials_support.h"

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
  struct MemoryDeleter { void operator()(void* p) const; };

  void Check(int flag, const char* call) const;
  int WorstComponent() const;

  // On the heap: C callbacks hold its address (sundials_support.h).
  std::unique_ptr<sundials::Callback> callback_;
  SolverConfig config_;
  int n_ = 0;
  double t_ = 0.0;
  bool initialized_ = false;
  long restarts_ = 0;
  long crossings_found_ = 0;
  std::vector<int> crossings_;
  SolverStats before_restart_;  // CVODE's counters restart at CVodeReInit
  SolverStats Counters() const;  // CVODE's counters since the last restart
  sundials::ContextPtr sunctx_;
  sundials::VectorPtr y_;
  sundials::MatrixPtr matrix_;
  sundials::LinearSolverPtr linear_solver_;
  sundials::NonlinearSolverPtr nonlinear_solver_;
  std::unique_ptr<void, MemoryDeleter> cvode_;
};

}  // namespace blockflow
