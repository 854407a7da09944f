// Zero crossings and modes (docs/semantics.md), end to end: event times
// against closed forms with every variable-step solver (a bouncing ball's
// impacts, a limited integrator reaching and leaving its limit, a relay
// oscillator's switching times, a hit crossing of a sine), what locating a
// crossing buys (the integral of |sin|), what `zero_crossing: false` and
// fixed-step solvers do instead, and the Zeno limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>
#include <string>
#include <vector>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

constexpr double kPi = std::numbers::pi;

struct Recorded {
  double t;
  std::string block;
  int function;
  int direction;
};

class EventList final : public EventSink {
 public:
  void Event(double t, const std::string& block, int function, int direction) override {
    events.push_back({t, block, function, direction});
  }
  std::vector<Recorded> events;
};

struct ZcRun {
  LoadedDiagram loaded;
  MemorySink sink;
  EventList events;
  SolverStats stats;
};

// Loads `yaml` with `solver` as its solver: section, and runs it.
void Simulate(const std::string& yaml, const std::string& solver, ZcRun& run) {
  const BlockRegistry registry = BuiltinBlockRegistry();
  run.loaded = LoadDiagramFromString("file_format: 1\nsolver: " + solver + "\n" + yaml, "zc.yaml", registry);
  Simulator sim(*run.loaded.diagram, run.loaded.options);
  sim.SetLog(run.loaded.log_signals, &run.sink);
  sim.SetEventLog(&run.events);
  sim.Run();
  run.stats = sim.solver_stats();
}

std::vector<double> TimesOf(const ZcRun& run, const std::string& block) {
  std::vector<double> t;
  for (const Recorded& e : run.events.events)
    if (e.block == block) t.push_back(e.t);
  return t;
}

// Every variable-step solver, tight.
const char* const kVariableStep[] = {
    "{type: ode45, rtol: 1e-10, atol: 1e-12}",  "{type: ode23, rtol: 1e-10, atol: 1e-12}",
    "{type: ode78, rtol: 1e-10, atol: 1e-12}",  "{type: ode15s, rtol: 1e-10, atol: 1e-12}",
    "{type: ode113, rtol: 1e-10, atol: 1e-12}", "{type: auto, rtol: 1e-10, atol: 1e-12}",
};

class ZeroCrossingTest : public ::testing::TestWithParam<const char*> {};
INSTANTIATE_TEST_SUITE_P(VariableStep, ZeroCrossingTest, ::testing::ValuesIn(kVariableStep));

// A ball dropped from h0 = 10 m: its velocity integrator is reset to
// -0.8 v when the position falls through 0.
const char* const kBall = R"(name: ball
t_end: T_END
log_dt: 0.01
blocks:
  gravity: {type: constant, value: -9.81}
  vel: {type: integrator, initial: 0, reset: falling, initial_source: external}
  pos: {type: integrator, initial: 10}
  bounce: {type: gain, k: -0.8}
connections:
  - gravity.y -> vel.u
  - vel.y -> pos.u
  - pos.y -> vel.reset
  - vel.y -> bounce.u
  - bounce.y -> vel.x0
log: [pos.y, vel.y]
)";

std::string Ball(double t_end) {
  std::string yaml = kBall;
  yaml.replace(yaml.find("T_END"), 5, std::to_string(t_end));
  return yaml;
}

// Impact k (k = 0, 1, ...): t_0 = sqrt(2 h0 / g), then each flight lasts
// 2 e^k v_0 / g with v_0 = g t_0.
std::vector<double> ImpactTimes(int n) {
  const double g = 9.81, e = 0.8, t0 = std::sqrt(2.0 * 10.0 / g), v0 = g * t0;
  std::vector<double> t = {t0};
  for (int k = 1; k < n; ++k) t.push_back(t.back() + 2.0 * std::pow(e, k) * v0 / g);
  return t;
}

TEST_P(ZeroCrossingTest, BouncingBallImpactsAtTheClosedFormTimes) {
  ZcRun run;
  Simulate(Ball(12.0), GetParam(), run);
  const std::vector<double> got = TimesOf(run, "vel");
  const std::vector<double> exact = ImpactTimes(10);
  ASSERT_GE(got.size(), exact.size());
  double worst = 0.0;
  for (size_t k = 0; k < exact.size(); ++k) {
    EXPECT_NEAR(got[k], exact[k], 1e-9) << "impact " << k;
    worst = std::max(worst, std::fabs(got[k] - exact[k]));
  }
  for (const Recorded& e : run.events.events) EXPECT_EQ(e.direction, -1);
  RecordProperty("worst_impact_time_error", std::to_string(worst));
  // The ball never goes below the floor by more than the root tolerance.
  const int pos = run.sink.FindColumn("pos.y[0]");
  for (size_t r = 0; r < run.sink.num_rows(); ++r) EXPECT_GT(run.sink.value(r, pos), -1e-9);
}

// x' = cos(pi t), x <= 0.5 / pi: x = sin(pi t) / pi reaches the limit at
// t = 1/6 and is held there until cos(pi t) turns negative at t = 1/2.
const char* const kLimited = R"(name: limited
t_end: 1
log_dt: 0.05
blocks:
  u: {type: sine, frequency: 0.5, phase: 1.5707963267948966}
  x: {type: integrator, upper: 0.15915494309189535}
connections:
  - u.y -> x.u
log: [x.y]
)";

TEST_P(ZeroCrossingTest, LimitedIntegratorReachesAndLeavesItsLimitExactly) {
  ZcRun run;
  Simulate(kLimited, GetParam(), run);
  const std::vector<double> t = TimesOf(run, "x");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[0], 1.0 / 6.0, 1e-9);
  EXPECT_NEAR(t[1], 0.5, 1e-9);
  const int x = run.sink.FindColumn("x.y[0]");
  for (size_t r = 0; r < run.sink.num_rows(); ++r) {
    const double tr = run.sink.times()[r];
    const double exact = tr < 1.0 / 6.0 ? std::sin(kPi * tr) / kPi
                         : tr <= 0.5    ? 0.5 / kPi
                                        : (0.5 + std::sin(kPi * tr) - 1.0) / kPi;
    EXPECT_NEAR(run.sink.value(r, x), exact, 1e-8) << "t = " << tr;
  }
}

// A relay with hysteresis +-a drives an integrator x' = r: r = +1 until x
// reaches a (at t = a), then -1 until x reaches -a (t = 3a), ...
const char* const kRelayOscillator = R"(name: relay
t_end: 3
log_dt: 0.1
blocks:
  r: {type: relay, on_point: 0.3, off_point: -0.3, on_value: -1, off_value: 1}
  x: {type: integrator}
connections:
  - x.y -> r.u
  - r.y -> x.u
log: [x.y, r.y]
)";

TEST_P(ZeroCrossingTest, RelayOscillatorSwitchesWithTheAnalyticPeriod) {
  ZcRun run;
  Simulate(kRelayOscillator, GetParam(), run);
  const std::vector<double> t = TimesOf(run, "r");
  // Switching at a, 3a, 5a, ...: a period of 4a = 1.2 s.
  ASSERT_EQ(t.size(), 5u);
  for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k], 0.3 * (2.0 * k + 1.0), 1e-9) << k;
  const int x = run.sink.FindColumn("x.y[0]");
  for (size_t r = 0; r < run.sink.num_rows(); ++r) EXPECT_LE(std::fabs(run.sink.value(r, x)), 0.3 + 1e-9);
}

// hit_crossing on sin(pi t): crossings at every whole second; count says
// how many so far.
const char* const kHits = R"(name: hits
t_end: 3.5
log_dt: 0.25
blocks:
  u: {type: sine, frequency: 0.5}
  hit: {type: hit_crossing, direction: DIRECTION}
  area: {type: integrator}
connections:
  - u.y -> hit.u
  - u.y -> area.u
log: [hit.count, hit.y]
)";

TEST_P(ZeroCrossingTest, HitCrossingCountsAndTimesTheCrossings) {
  for (const auto& [direction, first, step] :
       {std::tuple{"either", 1.0, 1.0}, std::tuple{"falling", 1.0, 2.0}, std::tuple{"rising", 2.0, 2.0}}) {
    std::string yaml = kHits;
    yaml.replace(yaml.find("DIRECTION"), 9, direction);
    ZcRun run;
    Simulate(yaml, GetParam(), run);
    const std::vector<double> t = TimesOf(run, "hit");
    ASSERT_FALSE(t.empty()) << direction;
    for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k], first + step * k, 1e-9) << direction << " " << k;
    EXPECT_EQ(t.size(), static_cast<size_t>(std::floor((3.5 - first) / step)) + 1) << direction;
    // count at each logged time: the crossings before it. (At a whole
    // second, sin(pi t) in floating point is a few 1e-16 off zero, on either
    // side: the crossing may come just after the row.)
    const int count = run.sink.FindColumn("hit.count[0]");
    for (size_t r = 0; r < run.sink.num_rows(); ++r) {
      const double tr = run.sink.times()[r];
      if (std::fabs(tr - std::round(tr)) < 1e-6) continue;
      const double expected = tr < first - 1e-9 ? 0.0 : std::floor((tr - first) / step + 1e-9) + 1.0;
      EXPECT_EQ(run.sink.value(r, count), expected) << direction << " t = " << tr;
    }
    EXPECT_EQ(run.stats.zero_crossings, static_cast<long>(t.size()));
  }
}

// The integral of |sin(pi t)| over [0, 2.9] is (5 - cos(0.9 pi)) / pi.
// Located, abs's kinks at t = 1 and 2 are step boundaries, and the answer
// is as accurate as the tolerance; found only at major steps
// (zero_crossing: false, a major step every 0.7 s) they are late.
const double kAbsArea = (5.0 - std::cos(0.9 * kPi)) / kPi;
const char* const kAbs = R"(name: abs
t_end: 2.9
log_dt: 0.7
blocks:
  u: {type: sine, frequency: 0.5}
  a: {type: abs, zero_crossing: LOCATE}
  area: {type: integrator}
connections:
  - u.y -> a.u
  - a.y -> area.u
log: [area.y]
)";

double AbsArea(const std::string& solver, bool locate) {
  std::string yaml = kAbs;
  yaml.replace(yaml.find("LOCATE"), 6, locate ? "true" : "false");
  ZcRun run;
  Simulate(yaml, solver, run);
  return run.sink.value(run.sink.num_rows() - 1, 0);
}

TEST_P(ZeroCrossingTest, LocatingAbsKinkMakesItsIntegralExact) {
  // ode78 (Fehlberg 7(8)) is held to 1e-7: on a quadrature such as this
  // one, y' = f(t), its error estimate nearly vanishes and its steps are
  // too long for the tolerance; without abs it is 3e-8 off too
  // (docs/solvers.md).
  const bool fehlberg = std::string(GetParam()).find("ode78") != std::string::npos;
  EXPECT_NEAR(AbsArea(GetParam(), true), kAbsArea, fehlberg ? 1e-7 : 1e-8);
}

TEST(ZeroCrossingModesTest, UnlocatedCrossingsAreFoundAtMajorSteps) {
  // Without location the mode of abs changes at the major step after the
  // kink: between the kink and that step abs passes -|sin|, so the area
  // is off by far more than the tolerance.
  const std::string solver = "{type: ode45, rtol: 1e-10, atol: 1e-12}";
  const double unlocated = AbsArea(solver, false);
  EXPECT_GT(std::fabs(unlocated - kAbsArea), 1e-2) << unlocated;
  std::string yaml = kAbs;
  yaml.replace(yaml.find("LOCATE"), 6, "false");
  ZcRun run;
  Simulate(yaml, solver, run);
  // The events are at the major steps (multiples of 0.7 s) after each kink.
  const std::vector<double> t = TimesOf(run, "a");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0], 2 * 0.7);
  EXPECT_DOUBLE_EQ(t[1], 3 * 0.7);
}

TEST(ZeroCrossingModesTest, SolverZeroCrossingOffTurnsEveryBlocksLocationOff) {
  std::string yaml = kAbs;
  yaml.replace(yaml.find("LOCATE"), 6, "true");
  ZcRun run;
  Simulate(yaml, "{type: ode45, rtol: 1e-10, atol: 1e-12, zero_crossing: off}", run);
  const std::vector<double> t = TimesOf(run, "a");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0], 2 * 0.7);
}

TEST(ZeroCrossingModesTest, FixedStepSolversFindCrossingsAtStepEnds) {
  // ode4 with h = 0.01: the relay switches at the end of the step in which
  // x passed +-a; each period is then a few steps longer than 4a, never
  // shorter.
  ZcRun run;
  Simulate(kRelayOscillator, "{type: ode4, h: 0.01}", run);
  const std::vector<double> t = TimesOf(run, "r");
  ASSERT_GE(t.size(), 4u);
  for (size_t k = 0; k < t.size(); ++k) {
    const double steps = t[k] / 0.01;
    EXPECT_NEAR(steps, std::round(steps), 1e-6) << "not at a step end: " << t[k];
  }
  EXPECT_GE(t[0], 0.3 - 1e-12);
  EXPECT_LE(t[0], 0.31 + 1e-12);
}

TEST(ZeroCrossingModesTest, ZenoBallStopsTheRunNamingTheBlock) {
  // The impacts of the ball accumulate at t_0 (1 + 2e / (1 - e)) = 12.85 s:
  // near it, crossings follow each other at one time (within 1e-12 t) and
  // the run stops. (With ode45 at 1e-10 about 10 come that close before
  // the bounces are too small to resolve and the ball falls through the
  // floor: the limit here is 5; docs/solvers.md.)
  const double zeno = ImpactTimes(1)[0] * (1.0 + 2.0 * 0.8 / (1.0 - 0.8));
  ZcRun run;
  try {
    Simulate(Ball(20.0), "{type: ode45, rtol: 1e-10, atol: 1e-12, max_consecutive_crossings: 5}", run);
    FAIL() << "the run did not stop; " << run.events.events.size() << " events, the last at " << run.events.events.back().t;
  } catch (const SimulationError& e) {
    EXPECT_EQ(e.block(), "vel") << e.what();
    EXPECT_NEAR(e.time(), zeno, 1e-6) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_consecutive_crossings = 5"), std::string::npos) << e.what();
  }
  // The rows before the failure are kept, up to about the Zeno time.
  ASSERT_GT(run.sink.num_rows(), 0u);
  EXPECT_GT(run.sink.times().back(), zeno - 0.02);
}

// A step at t = 0 is already final at t = 0, so what it drives starts in
// the modes that value puts it in: here both saturations at their limits
// from the first sample, through a chain in which each block's mode
// depends on the one before (the modes are set until they settle). With a
// continuous state and without (no solver, no crossing ever located).
TEST(ZeroCrossingModesTest, ModesAtTheStartSeeAStepAtTimeZero) {
  for (const bool with_state : {false, true}) {
    SCOPED_TRACE(with_state ? "with an integrator" : "without a continuous state");
    std::string yaml = R"(name: step0
t_end: 0.5
log_dt: 0.1
blocks:
  u: {type: step, time: 0, final: 1}
  g: {type: gain, k: 2}
  s1: {type: saturation, upper: 0.5}
  k: {type: gain, k: 4}
  s2: {type: saturation, upper: 1}
connections:
  - u.y -> g.u
  - g.y -> s1.u
  - s1.y -> k.u
  - k.y -> s2.u
log: [s1.y, s2.y]
)";
    if (with_state) {
      yaml.replace(yaml.find("log: ["), 6, "log: [area.y, ");
      yaml += "";
      yaml.replace(yaml.find("connections:\n"), 13, "connections:\n  - s2.y -> area.u\n");
      yaml.replace(yaml.find("blocks:\n"), 8, "blocks:\n  area: {type: integrator}\n");
    }
    ZcRun run;
    Simulate(yaml, "{type: ode45, rtol: 1e-10, atol: 1e-12}", run);
    ASSERT_EQ(run.sink.num_rows(), 6u);
    const int col = with_state ? 1 : 0;
    for (size_t r = 0; r < run.sink.num_rows(); ++r) {
      EXPECT_EQ(run.sink.value(r, col), 0.5) << "s1 at t = " << run.sink.times()[r];
      EXPECT_EQ(run.sink.value(r, col + 1), 1.0) << "s2 at t = " << run.sink.times()[r];
    }
    if (with_state) EXPECT_NEAR(run.sink.value(5, 0), 0.5, 1e-12);  // the integral of s2 = 1 over 0.5 s
  }
}

TEST(ZeroCrossingModesTest, SaturationHoldsItsBranchUntilTheCrossing) {
  // sin(pi t) limited to [-0.5, 0.5] and integrated over [0, 1]: the limit
  // holds from 1/6 to 5/6, so the area is
  // 2 * integral_0^{1/6} sin(pi t) dt + 0.5 * (5/6 - 1/6).
  const std::string yaml = R"(name: sat
t_end: 1
log_dt: 0.5
blocks:
  u: {type: sine, frequency: 0.5}
  s: {type: saturation, lower: -0.5, upper: 0.5}
  area: {type: integrator}
connections:
  - u.y -> s.u
  - s.y -> area.u
log: [area.y, s.y]
)";
  ZcRun run;
  Simulate(yaml, "{type: ode45, rtol: 1e-10, atol: 1e-12}", run);
  const double exact = 2.0 * (1.0 - std::cos(kPi / 6.0)) / kPi + 0.5 * (4.0 / 6.0);
  EXPECT_NEAR(run.sink.value(run.sink.num_rows() - 1, 0), exact, 1e-9);
  const std::vector<double> t = TimesOf(run, "s");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[0], 1.0 / 6.0, 1e-9);
  EXPECT_NEAR(t[1], 5.0 / 6.0, 1e-9);
}

}  // namespace
}  // namespace blockflow
