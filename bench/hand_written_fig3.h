// The paper's Figure 3 loop (SMC on a LESO, quadrotor attitude, wind gust)
// written by hand, with no engine: what a competent engineer would write
// for this one simulation, as the reference the engine is measured against.
// It computes what diagrams/fig3_smc_leso.yaml computes, by docs/semantics.md and docs/paper_blocks.md alone.
//
// Continuous state (18), in the engine's order (block declaration order):
//   x[0..5]   plant  [phi, theta, psi, phidot, thetadot, psidot]
//   x[6..14]  LESO   [z1, z2, z3] per axis (channel-major)
//   x[15..17] wind   d per axis (shaping filter)
//
// At every major step t_k (the 50 Hz hits k * 0.02 and t_end), in the order of
// docs/semantics.md#order-of-work: (1) the step reference, the SMC law on z(t_k), the mixer (the 4x4
// allocation solved in closed form, each w_i clamped to [0, 1000^2]), the
// rotors' forward equations and the noise output sqrt(power/Tn) z_k;
// (2) the row is logged; (3) the noise draws its next three normals;
// (4) the 18 states are integrated to the next major step with tau and q
// held: CVODE (BDF, Newton, dense, rtol 1e-6, atol 1e-8, max_num_steps
// 100000) re-initialised at t_k with its stop time at t_{k+1}, or RK4 with
// the interval split into ceil(span / h - 1e-9) equal steps (the engine's
// ode4 rule: 0.02 / 1e-3 is 20 in doubles, but a span t_{k+1} - t_k carries
// the rounding of t, so a bare ceil would sometimes give 21).
//
// Only engine/random.h (the portable MT19937 stream of docs/semantics.md#random-streams) comes
// from blockflow. Nothing allocates inside Run() once the log is reserved.
#pragma once

#include <memory>
#include <vector>

#include "blockflow/engine/random.h"

namespace blockflow::bench {

// The columns of a logged row, in the order of the diagram's `log:`
// (plant.angles, ctrl.u, observer.z, wind.d).
inline constexpr int kFig3LogWidth = 3 + 3 + 9 + 3;
inline constexpr int kFig3StateSize = 6 + 9 + 3;

struct HandWrittenFig3Options {
  enum class Solver { kCvode, kOde4 };
  Solver solver = Solver::kCvode;
  double h = 1e-3;       // ode4 step
  double t_end = 10.0;
  bool keep_log = true;  // false: keep only the last row (long runs)
};

// Summed over every interval between major steps, like the engine's
// SolverStats (CVODE's counters restart at CVodeReInit).
struct HandWrittenFig3Stats {
  long steps = 0;
  long rhs_evaluations = 0;       // CVODE: nfe + nfeLS (difference-quotient Jacobians)
  long jacobian_evaluations = 0;  // CVODE only
  long restarts = 0;
  long major_steps = 0;
};

struct HandWrittenFig3Result {
  std::vector<double> times;   // one per logged row
  std::vector<double> values;  // kFig3LogWidth per row
  double last_row[kFig3LogWidth] = {};
  HandWrittenFig3Stats stats;
};

// What the continuous blocks read over one interval: the zero-order hold.
struct Fig3Held {
  double tau[3];  // rotors.tau, the torque applied
  double q[3];    // noise.y
};

// x' = f(x) of the 18 states with the held inputs (autonomous: the step
// reference is not read by any continuous block).
void Fig3Derivatives(const double* x, const Fig3Held& held, double* xdot);

// Allocates the solver once; Run() may be called many times.
class HandWrittenFig3 {
 public:
  explicit HandWrittenFig3(HandWrittenFig3Options options = {});
  ~HandWrittenFig3();
  HandWrittenFig3(const HandWrittenFig3&) = delete;
  HandWrittenFig3& operator=(const HandWrittenFig3&) = delete;

  // Simulates from t = 0 to t_end. Throws std::runtime_error if CVODE fails.
  const HandWrittenFig3Result& Run();
  const HandWrittenFig3Result& result() const { return result_; }

 private:
  struct Cvode;  // SUNDIALS objects, kept out of this header
  void AdvanceCvode(double t, double t_next);
  void AdvanceRk4(double t, double t_next);

  HandWrittenFig3Options options_;
  HandWrittenFig3Result result_;
  Fig3Held held_{};
  double x_[kFig3StateSize] = {};
  double k1_[kFig3StateSize], k2_[kFig3StateSize], k3_[kFig3StateSize], k4_[kFig3StateSize],
      tmp_[kFig3StateSize];
  PortableRandom random_;
  std::unique_ptr<Cvode> cvode_;
};

// One run with fresh solver memory.
HandWrittenFig3Result RunHandWrittenFig3(const HandWrittenFig3Options& options = {});

}  // namespace blockflow::bench
