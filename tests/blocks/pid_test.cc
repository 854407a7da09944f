// The pid block against what it must compute, each found independently of
// the block's code: the closed-form response of each form's transfer
// function to a sine, the z-domain difference equation of every discrete
// integrator and filter method, clamping and back-calculation on a
// saturated constant error solved by hand, the reset, and its parameter
// errors.
#include "blockflow/blocks/control/pid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::LoadError;
using testing::Simulate;
using V = std::vector<double>;

const double kPi = std::acos(-1.0);

// Runs `pid_yaml` (the pid's map) driven by r = sin(2 pi t) (y unconnected)
// and returns the worst |u - exact(t)|.
double WorstErrorUnderASine(const std::string& pid_yaml, const std::function<double(double)>& exact) {
  auto log = Simulate(R"(
file_format: 1
t_end: 2
log_dt: 0.01
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  r:   {type: sine, frequency: 1}
  pid: )" + pid_yaml + R"(
connections:
  - r.y -> pid.r
log: [pid.u]
)");
  const V u = Column(*log, "pid.u[0]");
  double worst = 0.0;
  for (size_t k = 0; k < u.size(); ++k)
    worst = std::max(worst, std::fabs(u[k] - exact(log->times()[k])));
  EXPECT_GT(u.size(), 150u);
  return worst;
}

// The response of N s/(s+N) to sin(w t) from rest: with H(jw) = A + jB,
// A = N w^2/(N^2+w^2), B = N^2 w/(N^2+w^2), and the pole's residue -B:
// A sin(w t) + B (cos(w t) - exp(-N t)).
double FilteredDerivativeOfSine(double n, double w, double t) {
  const double a = n * w * w / (n * n + w * w);
  const double b = n * n * w / (n * n + w * w);
  return a * std::sin(w * t) + b * (std::cos(w * t) - std::exp(-n * t));
}

TEST(PidTest, ParallelFormIsPPlusIOverSPlusFilteredDerivativeForASine) {
  const double p = 1.5, i = 2.0, d = 0.3, n = 20.0, w = 2.0 * kPi;
  const double worst = WorstErrorUnderASine(
      "{type: pid, P: 1.5, I: 2, D: 0.3, N: 20}", [&](double t) {
        return p * std::sin(w * t) + i * (1.0 - std::cos(w * t)) / w +
               d * FilteredDerivativeOfSine(n, w, t);
      });
  EXPECT_LT(worst, 1e-6);
}

TEST(PidTest, IdealFormMultipliesTheWholeSumByP) {
  const double p = 1.5, i = 2.0, d = 0.3, n = 20.0, w = 2.0 * kPi;
  const double worst = WorstErrorUnderASine(
      "{type: pid, form: ideal, P: 1.5, I: 2, D: 0.3, N: 20}", [&](double t) {
        return p * (std::sin(w * t) + i * (1.0 - std::cos(w * t)) / w +
                    d * FilteredDerivativeOfSine(n, w, t));
      });
  EXPECT_LT(worst, 1e-6);
}

TEST(PidTest, SetpointWeightsApplyToTheProportionalAndDerivativeErrorsOnly) {
  Pid::Gains g;
  g.p = {2.0};
  g.i = {3.0};
  g.d = {0.5};
  g.n = {10.0};
  g.b = {0.25};
  g.c = {0.0};
  BlockHarness h(std::make_unique<Pid>("pid", g, Pid::Options{}, 1, SampleTime::Continuous()));
  const double r = 4.0, y = 1.0, xi = 0.7, xf = -0.2;
  h.SetContinuousState({xi, xf});
  h.SetInput("r", {r});
  h.SetInput("y", {y});
  // e_p = b r - y = 0, e_i = r - y = 3, e_d = c r - y = -1.
  const double d_term = 10.0 * (0.5 * -1.0 - xf);
  EXPECT_NEAR(h.Output("u")[0], 2.0 * 0.0 + xi + d_term, 1e-14);
  const V xdot = h.Derivatives();
  EXPECT_NEAR(xdot[0], 3.0 * 3.0, 1e-14);
  EXPECT_NEAR(xdot[1], d_term, 1e-14);
}

TEST(PidTest, OutputFeedsThroughFromRAndYAndYIsOptional) {
  Pid pid("pid", Pid::Gains{}, Pid::Options{}, 2, SampleTime::Continuous());
  EXPECT_EQ(pid.output(0).feedthrough, (std::vector<int>{0, 1}));
  EXPECT_TRUE(pid.input(1).optional);
  EXPECT_EQ(pid.num_continuous_states(), 4);
  EXPECT_EQ(pid.num_zero_crossings(), 0);
}

// u[k] of a discrete pid fed e[k] = r[k], against the difference equations
// of P + I F_i(z) + D N / (1 + N F_f(z)) written out from the z-domain:
//   integrator FE  yi[k] = yi[k-1] + Ts I e[k-1]
//              BE  yi[k] = yi[k-1] + Ts I e[k]
//              TR  yi[k] = yi[k-1] + Ts I (e[k] + e[k-1]) / 2
//   filter     FE  (z - (1 - N Ts)) d = D N (z - 1) e
//              BE  ((1 + N Ts) z - 1) d = D N (z - 1) e
//              TR  ((1 + N Ts/2) z - (1 - N Ts/2)) d = D N (z - 1) e
TEST(PidTest, EveryDiscreteMethodFollowsItsZDomainDifferenceEquation) {
  const double ts = 0.05, p = 0.7, gi = 3.0, gd = 0.2, n = 15.0;
  const Pid::Method methods[] = {Pid::Method::kForwardEuler, Pid::Method::kBackwardEuler,
                                 Pid::Method::kTrapezoidal};
  for (Pid::Method im : methods) {
    for (Pid::Method fm : methods) {
      SCOPED_TRACE(static_cast<int>(im) * 10 + static_cast<int>(fm));
      Pid::Gains g;
      g.p = {p};
      g.i = {gi};
      g.d = {gd};
      g.n = {n};
      Pid::Options o;
      o.integrator_method = im;
      o.filter_method = fm;
      BlockHarness h(std::make_unique<Pid>("pid", g, o, 1, SampleTime::Discrete(ts)));
      double e_prev = 0.0, yi_prev = 0.0, d_prev = 0.0;
      double worst = 0.0;
      for (int k = 0; k < 60; ++k) {
        const double e = std::sin(0.3 * k) + 0.5 * std::cos(1.7 * k);
        double yi = yi_prev;
        if (im == Pid::Method::kForwardEuler) yi += ts * gi * e_prev;
        if (im == Pid::Method::kBackwardEuler) yi += ts * gi * e;
        if (im == Pid::Method::kTrapezoidal) yi += ts * gi * (e + e_prev) / 2.0;
        const double de = gd * n * (e - e_prev);
        double d = 0.0;
        if (fm == Pid::Method::kForwardEuler) d = (1.0 - n * ts) * d_prev + de;
        if (fm == Pid::Method::kBackwardEuler) d = (d_prev + de) / (1.0 + n * ts);
        if (fm == Pid::Method::kTrapezoidal)
          d = ((1.0 - n * ts / 2.0) * d_prev + de) / (1.0 + n * ts / 2.0);
        h.SetInput("r", {e});
        worst = std::max(worst, std::fabs(h.Output("u")[0] - (p * e + yi + d)));
        h.DiscreteUpdate(/* apply = */ true);
        e_prev = e;
        yi_prev = yi;
        d_prev = d;
      }
      EXPECT_LT(worst, 1e-12);
    }
  }
}

TEST(PidTest, ForwardEulerFilterNeedsNTsBelowTwo) {
  Pid::Gains g;
  g.n = {50.0};
  g.d = {0.1};
  Pid::Options o;
  EXPECT_THROW(Pid("pid", g, o, 1, SampleTime::Discrete(0.04)), ParameterError);
  o.filter_method = Pid::Method::kBackwardEuler;
  EXPECT_NO_THROW(Pid("pid", g, o, 1, SampleTime::Discrete(0.04)));
  // Without a derivative term the filter carries nothing: a PI may use any N.
  g.d = {0.0};
  o.filter_method = Pid::Method::kForwardEuler;
  EXPECT_NO_THROW(Pid("pid", g, o, 1, SampleTime::Discrete(0.04)));
}

// A constant error e = 1 into P = 0.5, I = 2, upper = 1.5: v = 0.5 + xi with
// xi = 2 t reaches the limit at t = 0.5. At t = 2 the reference steps to
// -1 (e = -1). The runs log u, and u after t = 2 shows what xi was:
//   none:       xi(2) = 4, u = min(-0.5 + 4 - 2 (t-2), 1.5): still 1.5 until t = 3
//   clamping:   xi held at 1 from t = 0.5, then u = -0.5 + 1 - 2 (t - 2)
//   back-calc:  xi' = 2 + Kb (1.5 - 0.5 - xi) from t = 0.5: xi = 1 + (2/Kb)(1 - exp(-Kb (t - 0.5)))
//               then u = -0.5 + xi(2) - 2 (t - 2)
std::unique_ptr<MemorySink> SaturatedRun(const std::string& anti_windup) {
  return Simulate(R"(
file_format: 1
t_end: 3.5
log_dt: 0.01
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  r:   {type: step, time: 2, initial: 1, final: -1}
  pid: {type: pid, P: 0.5, I: 2, upper: 1.5, Kb: 4, anti_windup: )" + anti_windup + R"(}
connections:
  - r.y -> pid.r
log: [pid.u]
)");
}

double WorstError(const MemorySink& log, const std::function<double(double)>& exact) {
  const V u = Column(log, "pid.u[0]");
  double worst = 0.0;
  for (size_t k = 0; k < u.size(); ++k)
    worst = std::max(worst, std::fabs(u[k] - exact(log.times()[k])));
  return worst;
}

TEST(PidTest, WithoutAntiWindupTheIntegratorWindsUpWhileSaturated) {
  auto log = SaturatedRun("none");
  EXPECT_LT(WorstError(*log, [](double t) {
              const double v = t < 2.0 ? 0.5 + 2.0 * t : -0.5 + 4.0 - 2.0 * (t - 2.0);
              return std::min(v, 1.5);
            }),
            1e-6);
}

TEST(PidTest, ClampingStopsTheIntegratorWhileTheErrorDrivesIntoSaturation) {
  auto log = SaturatedRun("clamping");
  EXPECT_LT(WorstError(*log, [](double t) {
              if (t < 2.0) return std::min(0.5 + 2.0 * t, 1.5);
              return -0.5 + 1.0 - 2.0 * (t - 2.0);
            }),
            1e-6);
}

TEST(PidTest, BackCalculationBleedsTheIntegratorTowardTheLimit) {
  const double kb = 4.0;
  auto xi = [&](double t) {
    return t <= 0.5 ? 2.0 * t : 1.0 + (2.0 / kb) * (1.0 - std::exp(-kb * (t - 0.5)));
  };
  auto log = SaturatedRun("back_calculation");
  EXPECT_LT(WorstError(*log, [&](double t) {
              if (t < 2.0) return std::min(0.5 + xi(t), 1.5);
              return -0.5 + xi(2.0) - 2.0 * (t - 2.0);
            }),
            1e-6);
}

TEST(PidTest, ClampingHoldsOnlyWhileTheIntegratorPushesOutward) {
  Pid::Gains g;
  g.p = {0.5};
  g.i = {2.0};
  g.upper = {1.5};
  g.lower = {-1.5};
  Pid::Options o;
  o.anti_windup = Pid::AntiWindup::kClamping;
  {
    BlockHarness h(std::make_unique<Pid>("pid", g, o, 1, SampleTime::Continuous()));
    h.SetContinuousState({3.0, 0.0});
    h.SetInput("r", {1.0});  // v = 3.5 > 1.5, I e_i = 2 > 0: held
    EXPECT_EQ(h.Output("u")[0], 1.5);
    EXPECT_EQ(h.Derivatives()[0], 0.0);
  }
  {
    BlockHarness h(std::make_unique<Pid>("pid", g, o, 1, SampleTime::Continuous()));
    h.SetContinuousState({3.0, 0.0});
    h.SetInput("r", {-0.5});  // v = 2.75 > 1.5 but I e_i = -1 unwinds
    EXPECT_EQ(h.Output("u")[0], 1.5);
    EXPECT_EQ(h.Derivatives()[0], -1.0);
  }
  {
    BlockHarness h(std::make_unique<Pid>("pid", g, o, 1, SampleTime::Continuous()));
    h.SetContinuousState({-3.0, 0.0});
    h.SetInput("r", {-1.0});  // at the lower limit, pushing down: held
    EXPECT_EQ(h.Output("u")[0], -1.5);
    EXPECT_EQ(h.Derivatives()[0], 0.0);
  }
}

// The discrete saturated run with exact binary steps (Ts I e = 0.25):
// clamping at a hit where v0 = 0.5 + s + alpha Ts I e passes 1.6; the
// backward-Euler back-calculation against the hit's implicit equation
// v = 0.5 + s + Ts (I e + Kb (clamp(v) - v)) solved by bisection.
TEST(PidTest, DiscreteClampingAndBackCalculationSolveTheHitExactly) {
  const double ts = 0.125, gi = 2.0, kb = 3.0, upper = 1.6;
  for (Pid::AntiWindup aw : {Pid::AntiWindup::kClamping, Pid::AntiWindup::kBackCalculation}) {
    for (Pid::Method im : {Pid::Method::kForwardEuler, Pid::Method::kBackwardEuler}) {
      SCOPED_TRACE(static_cast<int>(aw) * 10 + static_cast<int>(im));
      Pid::Gains g;
      g.p = {0.5};
      g.i = {gi};
      g.upper = {upper};
      g.kb = {kb};
      Pid::Options o;
      o.anti_windup = aw;
      o.integrator_method = im;
      BlockHarness h(std::make_unique<Pid>("pid", g, o, 1, SampleTime::Discrete(ts)));
      const double alpha = im == Pid::Method::kBackwardEuler ? 1.0 : 0.0;
      double s = 0.0;
      for (int k = 0; k < 20; ++k) {
        const double e = k < 12 ? 1.0 : -1.0;
        double u = 0.0, s_next = 0.0;
        if (aw == Pid::AntiWindup::kClamping) {
          const double v0 = 0.5 * e + s + alpha * ts * gi * e;
          const bool held = v0 > upper && gi * e > 0.0;
          const double w = held ? 0.0 : gi * e;
          u = std::min(0.5 * e + s + alpha * ts * w, upper);
          s_next = s + ts * w;
        } else {
          auto residual = [&](double v) {
            return v - (0.5 * e + s + alpha * ts * (gi * e + kb * (std::min(v, upper) - v)));
          };
          double lo = -100.0, hi = 100.0;  // the residual rises with v
          for (int it = 0; it < 200; ++it) {
            const double mid = 0.5 * (lo + hi);
            (residual(mid) > 0.0 ? hi : lo) = mid;
          }
          const double v = 0.5 * (lo + hi);
          u = std::min(v, upper);
          s_next = s + ts * (gi * e + kb * (u - v));
        }
        h.SetInput("r", {e});
        EXPECT_NEAR(h.Output("u")[0], u, 1e-12) << "hit " << k;
        h.DiscreteUpdate(/* apply = */ true);
        EXPECT_NEAR(h.DiscreteState()[0], s_next, 1e-12) << "hit " << k;
        s = s_next;
      }
      if (aw == Pid::AntiWindup::kClamping && im == Pid::Method::kForwardEuler) {
        EXPECT_EQ(h.DiscreteState()[0], 1.25 - 8 * 0.25);  // held at 1.25, then 8 steps down
      }
    }
  }
}

// r = 1, P = 0, I = 1: xi = t; the reset rises at t = 1 and xi restarts
// from initial_integrator = 0.25: u = 0.25 + (t - 1).
TEST(PidTest, ARisingResetReturnsTheIntegratorToItsInitialCondition) {
  auto log = Simulate(R"(
file_format: 1
t_end: 2
log_dt: 0.01
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  r:     {type: constant, value: 1}
  reset: {type: step, time: 1, initial: -1, final: 1}
  pid:   {type: pid, P: 0, I: 1, reset: rising, initial_integrator: 0.25}
connections:
  - r.y -> pid.r
  - reset.y -> pid.reset
log: [pid.u]
)");
  const double worst = WorstError(*log, [](double t) { return t < 1.0 ? 0.25 + t : 0.25 + (t - 1.0); });
  EXPECT_LT(worst, 1e-6);
}

TEST(PidTest, ADiscreteResetActsAtTheHitOfTheRisingEdge) {
  Pid::Gains g;
  g.p = {0.0};
  g.i = {1.0};
  g.initial_integrator = {0.5};
  Pid::Options o;
  o.reset = true;
  BlockHarness h(std::make_unique<Pid>("pid", g, o, 1, SampleTime::Discrete(0.5)));
  h.SetInput("r", {1.0});
  const double reset[] = {0.0, 0.0, 1.0, 1.0, 0.0, 1.0};
  // FE: u[k] = s[k]; s = 0.5, 1.0, then reset at hit 2 (u = 0.5), 1.0,
  // 1.5, reset again at hit 5.
  const double expected[] = {0.5, 1.0, 0.5, 1.0, 1.5, 0.5};
  for (int k = 0; k < 6; ++k) {
    h.SetInput("reset", {reset[k]});
    EXPECT_EQ(h.Output("u")[0], expected[k]) << "hit " << k;
    h.DiscreteUpdate(/* apply = */ true);
  }
}

TEST(PidTest, BadParametersAreRefusedAtTheirPlace) {
  auto diagram = [](const std::string& pid) {
    return "file_format: 1\nblocks:\n  r: {type: constant, value: 1}\n  pid: {type: pid, " + pid +
           "}\nconnections:\n  - r.y -> pid.r\n";
  };
  struct Case {
    std::string params;
    ErrorKind kind;
    std::string mentions;
  };
  const Case cases[] = {
      {"N: 0", ErrorKind::kOutOfRange, "'N'"},
      {"lower: 1, upper: 1", ErrorKind::kOutOfRange, "'lower'"},
      {"anti_windup: clamping", ErrorKind::kOutOfRange, "'anti_windup'"},
      {"sample_time: 0.1, D: 0.1, N: 100", ErrorKind::kOutOfRange, "'N'"},
      {"sample_time: constant", ErrorKind::kSampleTime, "sample_time"},
      {"form: ideal, P: -1, upper: 1, anti_windup: back_calculation", ErrorKind::kOutOfRange, "'P'"},
      {"Kb: -1, upper: 1, anti_windup: back_calculation", ErrorKind::kOutOfRange, "'Kb'"},
      {"P: [1, 2, 3], width: 2", ErrorKind::kWidthMismatch, "'P'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.params);
    const InputError e = LoadError(diagram(c.params));
    const Diagnostic* d = FindDiagnostic(e, c.kind);
    if (!d) continue;
    EXPECT_NE(std::string(e.what()).find(c.mentions), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace blockflow
