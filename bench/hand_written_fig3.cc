#include "blockflow/bench/hand_written_fig3.h"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace blockflow::bench {

namespace {

// Table 1 and docs/paper_blocks.md#figure-3.
constexpr double kIxx = 0.094, kIyy = 0.094, kIzz = 0.086;
constexpr double kInertia[3] = {kIxx, kIyy, kIzz};
constexpr double kMass = 1.923, kGravity = 9.8;
constexpr double kArm = 0.2, kThrust = 2.5e-5, kMoment = 1.2e-6;
constexpr double kOmegaMin = 0.0, kOmegaMax = 1000.0;  // rad/s
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kReference[3] = {57.0 * kDeg, -86.0 * kDeg, 115.0 * kDeg};
constexpr double kStepTime = 0.0;
constexpr double kSmcK = 3.0, kSmcEta = 0.5;
constexpr double kOmegaO = 40.0;
constexpr double kTauS = 3.2, kRho = 0.5;
constexpr double kNoisePower = 1.0;
constexpr unsigned kNoiseSeed = 1;
constexpr double kTs = 0.02;  // the law's and the noise's period
constexpr double kNoiseTn = 0.02;

// b = 1/I, the controllers' nominal input gain.
constexpr double kB[3] = {1.0 / kIxx, 1.0 / kIyy, 1.0 / kIzz};

// Two times are one major step when this close (docs/semantics.md).
inline bool SameTime(double a, double b) {
  return std::fabs(a - b) <= 1e-12 * std::max(1.0, std::fabs(a));
}

int CvodeRhs(sunrealtype, N_Vector y, N_Vector ydot, void* user_data) {
  Fig3Derivatives(NV_DATA_S(y), *static_cast<const Fig3Held*>(user_data), NV_DATA_S(ydot));
  return 0;
}

void Check(int flag, const char* call) {
  if (flag < 0)
    throw std::runtime_error(std::string(call) + " failed (" + CVodeGetReturnFlagName(flag) + ")");
}

}  // namespace

void Fig3Derivatives(const double* x, const Fig3Held& held, double* xdot) {
  const double* angle = x;
  const double* rate = x + 3;
  const double* z = x + 6;
  const double* d = x + 15;
  // Plant (eq. 1), with the gust as an angular acceleration.
  xdot[0] = rate[0];
  xdot[1] = rate[1];
  xdot[2] = rate[2];
  xdot[3] = (kIyy - kIzz) / kIxx * rate[1] * rate[2] + held.tau[0] / kIxx + d[0];
  xdot[4] = (kIzz - kIxx) / kIyy * rate[0] * rate[2] + held.tau[1] / kIyy + d[1];
  xdot[5] = (kIxx - kIyy) / kIzz * rate[0] * rate[1] + held.tau[2] / kIzz + d[2];
  // LESO (eqs. 9-11) on the measured angle and the applied torque.
  for (int i = 0; i < 3; ++i) {
    const double w = kOmegaO;
    const double e = angle[i] - z[3 * i];
    xdot[6 + 3 * i] = z[3 * i + 1] + 3.0 * w * e;
    xdot[7 + 3 * i] = z[3 * i + 2] + 3.0 * w * w * e + kB[i] * held.tau[i];
    xdot[8 + 3 * i] = w * w * w * e;
  }
  // Shaping filter (eq. 2).
  for (int i = 0; i < 3; ++i) xdot[15 + i] = -d[i] / kTauS + kRho * held.q[i];
}

struct HandWrittenFig3::Cvode {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  void* memory = nullptr;

  ~Cvode() {
    CVodeFree(&memory);
    if (linear_solver) SUNLinSolFree(linear_solver);
    if (jacobian) SUNMatDestroy(jacobian);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

HandWrittenFig3::HandWrittenFig3(HandWrittenFig3Options options) : options_(options) {
  if (!(options_.t_end > 0.0)) throw std::invalid_argument("t_end must be > 0");
  if (!(options_.h > 0.0)) throw std::invalid_argument("h must be > 0");
  const size_t rows = static_cast<size_t>(std::floor(options_.t_end / kTs + 1e-9)) + 2;
  if (options_.keep_log) {
    result_.times.reserve(rows);
    result_.values.reserve(rows * kFig3LogWidth);
  }
  if (options_.solver != HandWrittenFig3Options::Solver::kCvode) return;
  cvode_ = std::make_unique<Cvode>();
  Cvode& c = *cvode_;
  Check(SUNContext_Create(nullptr, &c.context), "SUNContext_Create");
  c.y = N_VNew_Serial(kFig3StateSize, c.context);
  if (!c.y) throw std::runtime_error("N_VNew_Serial failed");
  N_VConst(0.0, c.y);
  c.memory = CVodeCreate(CV_BDF, c.context);
  if (!c.memory) throw std::runtime_error("CVodeCreate failed");
  Check(CVodeInit(c.memory, CvodeRhs, 0.0, c.y), "CVodeInit");
  Check(CVodeSetUserData(c.memory, &held_), "CVodeSetUserData");
  Check(CVodeSStolerances(c.memory, 1e-6, 1e-8), "CVodeSStolerances");
  Check(CVodeSetMaxNumSteps(c.memory, 100000), "CVodeSetMaxNumSteps");
  c.jacobian = SUNDenseMatrix(kFig3StateSize, kFig3StateSize, c.context);
  if (!c.jacobian) throw std::runtime_error("SUNDenseMatrix failed");
  c.linear_solver = SUNLinSol_Dense(c.y, c.jacobian, c.context);
  if (!c.linear_solver) throw std::runtime_error("SUNLinSol_Dense failed");
  Check(CVodeSetLinearSolver(c.memory, c.linear_solver, c.jacobian), "CVodeSetLinearSolver");
}

HandWrittenFig3::~HandWrittenFig3() = default;

void HandWrittenFig3::AdvanceCvode(double t, double t_next) {
  void* mem = cvode_->memory;
  N_Vector y = cvode_->y;
  HandWrittenFig3Stats& s = result_.stats;
  if (s.restarts > 0) {  // CVODE's counters restart at CVodeReInit: keep them
    long nst = 0, nfe = 0, nfe_ls = 0, nje = 0;
    CVodeGetNumSteps(mem, &nst);
    CVodeGetNumRhsEvals(mem, &nfe);
    CVodeGetNumLinRhsEvals(mem, &nfe_ls);
    CVodeGetNumJacEvals(mem, &nje);
    s.steps += nst;
    s.rhs_evaluations += nfe + nfe_ls;
    s.jacobian_evaluations += nje;
  }
  Check(CVodeReInit(mem, t, y), "CVodeReInit");
  ++s.restarts;
  Check(CVodeSetStopTime(mem, t_next), "CVodeSetStopTime");
  double t_reached = t;
  Check(CVode(mem, t_next, y, &t_reached, CV_NORMAL), "CVode");
}

void HandWrittenFig3::AdvanceRk4(double t0, double t_next) {
  const double span = t_next - t0;
  ++result_.stats.restarts;
  if (!(span > 0.0)) return;
  // As the engine's ode4: the margin keeps an interval that h divides up to
  // rounding from getting one extra, tiny step.
  const long steps = std::max(1L, static_cast<long>(std::ceil(span / options_.h - 1e-9)));
  const double h = span / static_cast<double>(steps);
  double* x = x_;
  for (long s = 0; s < steps; ++s) {
    Fig3Derivatives(x, held_, k1_);
    for (int i = 0; i < kFig3StateSize; ++i) tmp_[i] = x[i] + 0.5 * h * k1_[i];
    Fig3Derivatives(tmp_, held_, k2_);
    for (int i = 0; i < kFig3StateSize; ++i) tmp_[i] = x[i] + 0.5 * h * k2_[i];
    Fig3Derivatives(tmp_, held_, k3_);
    for (int i = 0; i < kFig3StateSize; ++i) tmp_[i] = x[i] + h * k3_[i];
    Fig3Derivatives(tmp_, held_, k4_);
    for (int i = 0; i < kFig3StateSize; ++i)
      x[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
  }
  result_.stats.steps += steps;
  result_.stats.rhs_evaluations += 4 * steps;
}

const HandWrittenFig3Result& HandWrittenFig3::Run() {
  const bool use_cvode = options_.solver == HandWrittenFig3Options::Solver::kCvode;
  double* x = use_cvode ? NV_DATA_S(cvode_->y) : x_;
  std::fill(x, x + kFig3StateSize, 0.0);  // every initial state is 0
  result_.times.clear();
  result_.values.clear();
  result_.stats = {};
  random_.Seed(kNoiseSeed);
  const double noise_gain = std::sqrt(kNoisePower / kNoiseTn);
  double noise[3];  // the current draws; the first is drawn at t = 0
  for (double& n : noise) n = random_.Normal();
  double u[3] = {0.0, 0.0, 0.0};  // ctrl.u, held between hits

  const double t_end = options_.t_end;
  long long k = 0;  // index of the next 50 Hz hit
  double t = 0.0;
  for (;;) {
    const bool hit = SameTime(static_cast<double>(k) * kTs, t);
    // 1. Outputs. The continuous ones are read from x where they are used.
    if (hit) {
      for (int i = 0; i < 3; ++i) {  // step reference and SMC law
        const double r = (t >= kStepTime || SameTime(t, kStepTime)) ? kReference[i] : 0.0;
        const double rdot = 0.0, rddot = 0.0;
        const double* z = x + 6 + 3 * i;
        const double e = z[0] - r;
        const double edot = z[1] - rdot;
        const double s = kSmcK * e + edot;
        const double sign = s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0);
        u[i] = -(kSmcK * edot - rddot + z[2]) / kB[i] - kSmcEta * sign;
      }
      // Mixer: U = [m g, u] -> rotor speeds, each w_i clamped.
      const double thrust = kMass * kGravity;
      const double sum = thrust / kThrust;
      const double a = u[0] / (kArm * kThrust), b = u[1] / (kArm * kThrust);
      const double yaw = u[2] / kMoment;
      const double even = 0.5 * (sum + yaw);  // w2 + w4
      const double odd = 0.5 * (sum - yaw);   // w1 + w3
      const double w_cmd[4] = {0.5 * (odd - b), 0.5 * (even - a), 0.5 * (odd + b),
                               0.5 * (even + a)};
      double omega[4];
      for (int i = 0; i < 4; ++i)
        omega[i] = w_cmd[i] <= kOmegaMin * kOmegaMin   ? kOmegaMin
                   : w_cmd[i] >= kOmegaMax * kOmegaMax ? kOmegaMax
                                                       : std::sqrt(w_cmd[i]);
      // Rotors: the torques of the speeds actually commanded.
      double w[4];
      for (int i = 0; i < 4; ++i) w[i] = omega[i] * omega[i];
      held_.tau[0] = kArm * kThrust * (w[3] - w[1]);
      held_.tau[1] = kArm * kThrust * (w[2] - w[0]);
      held_.tau[2] = kMoment * (w[1] + w[3] - w[0] - w[2]);
      for (int i = 0; i < 3; ++i) held_.q[i] = noise_gain * noise[i];
    }
    // 2. Log: plant.angles, ctrl.u, observer.z, wind.d.
    double* row = result_.last_row;
    std::copy(x, x + 3, row);
    std::copy(u, u + 3, row + 3);
    std::copy(x + 6, x + 15, row + 6);
    std::copy(x + 15, x + 18, row + 15);
    if (options_.keep_log) {
      result_.times.push_back(t);
      result_.values.insert(result_.values.end(), row, row + kFig3LogWidth);
    }
    // 3. Discrete update: the noise draws channel 0, 1, 2.
    if (hit) {
      for (double& n : noise) n = random_.Normal();
      ++k;
    }
    ++result_.stats.major_steps;
    if (t >= t_end || SameTime(t, t_end)) break;
    // 4. Integrate to the next major step with tau and q held.
    const double t_next = std::min(t_end, static_cast<double>(k) * kTs);
    if (use_cvode) AdvanceCvode(t, t_next);
    else AdvanceRk4(t, t_next);
    t = t_next;
  }
  if (use_cvode && result_.stats.restarts > 0) {  // the last interval's counters
    long nst = 0, nfe = 0, nfe_ls = 0, nje = 0;
    CVodeGetNumSteps(cvode_->memory, &nst);
    CVodeGetNumRhsEvals(cvode_->memory, &nfe);
    CVodeGetNumLinRhsEvals(cvode_->memory, &nfe_ls);
    CVodeGetNumJacEvals(cvode_->memory, &nje);
    result_.stats.steps += nst;
    result_.stats.rhs_evaluations += nfe + nfe_ls;
    result_.stats.jacobian_evaluations += nje;
  }
  return result_;
}

HandWrittenFig3Result RunHandWrittenFig3(const HandWrittenFig3Options& options) {
  HandWrittenFig3 sim(options);
  return sim.Run();
}

}  // namespace blockflow::bench
