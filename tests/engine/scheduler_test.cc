// The scheduler of docs/semantics.md, end to end: YAML diagrams loaded with
// LoadDiagramFromString, run by the Simulator into a MemorySink, compared
// with closed forms and with independent computations (hit times from
// integers, the exact ZOH discretisation by the matrix exponential).
#include "blockflow/engine/simulator.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/descriptor.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/registry.h"

namespace blockflow {
namespace {

// ---------------------------------------------------------------------------
// Test-only block types, registered next to the built-in ones so that the
// diagrams below can use them from YAML.

// test_delay: y[k] = x[k], x[k+1] = u[k], x[0] = initial (a unit delay).
//   u (width) -> y (width), no direct feedthrough; discrete at sample_time.
class TestDelay final : public Block {
 public:
  TestDelay(std::string name, std::vector<double> initial, SampleTime sample_time)
      : Block(std::move(name), "test_delay"), width_(static_cast<int>(initial.size())) {
    DeclareInputPort("u", width_);
    DeclareOutputPort("y", width_, /* feedthrough = */ {});
    initial_ = DeclareParameter("initial", std::move(initial));
    DeclareDiscreteState(width_, initial_);
    DeclareSampleTime(sample_time);
  }
  static BlockDescriptor Describe() {
    BlockDescriptor d;
    d.type = "test_delay";
    d.summary = "unit delay (test only)";
    d.equations = "y[k] = x[k], x[k+1] = u[k]";
    d.width_rule = WidthRule::kFromInput;
    ParamSpec st = SampleTimeParam("");
    st.required = true;
    d.params = {{.name = "initial",
                 .type = ParamType::kChannels,
                 .unit = "any",
                 .default_value = "0",
                 .doc = "x[0]"},
                st};
    d.inputs = {{.name = "u", .width = "width"}};
    d.outputs = {{.name = "y", .width = "width"}};
    return d;
  }
  static std::unique_ptr<Block> Make(const BlockArgs& args) {
    return std::make_unique<TestDelay>(args.id(), args.Channels("initial"),
                                       args.sample_time());
  }
  void CalcOutput(const BlockContext& c, int, double* y) const override {
    std::copy(c.discrete_state(), c.discrete_state() + width_, y);
  }
  void CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                          AbstractState*) const override {
    std::copy(c.input(0), c.input(0) + width_, xd_next);
  }

 private:
  int width_;
  int initial_;
};

// test_nan_after: a sampled source, y = t before `time`, NaN from then on.
class TestNanAfter final : public Block {
 public:
  TestNanAfter(std::string name, double time, SampleTime sample_time)
      : Block(std::move(name), "test_nan_after") {
    DeclareOutputPort("y", 1, {});
    time_ = DeclareParameter("time", {time});
    DeclareSampleTime(sample_time);
  }
  static BlockDescriptor Describe() {
    BlockDescriptor d;
    d.type = "test_nan_after";
    d.summary = "t, then NaN (test only)";
    d.width_rule = WidthRule::kNone;
    ParamSpec st = SampleTimeParam("");
    st.required = true;
    d.params = {{.name = "time",
                 .type = ParamType::kReal,
                 .unit = "s",
                 .required = true,
                 .doc = "when NaN starts"},
                st};
    d.outputs = {{.name = "y", .width = "1"}};
    return d;
  }
  static std::unique_ptr<Block> Make(const BlockArgs& args) {
    return std::make_unique<TestNanAfter>(args.id(), args.Real("time"), args.sample_time());
  }
  void CalcOutput(const BlockContext& c, int, double* y) const override {
    y[0] = c.time() < c.scalar_parameter(time_) ? c.time()
                                                : std::numeric_limits<double>::quiet_NaN();
  }

 private:
  int time_;
};

// "1.23e-09", for RecordProperty.
std::string Sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

const BlockRegistry& Registry() {
  static const BlockRegistry registry = [] {
    BlockRegistry r = BuiltinBlockRegistry();
    r.Register(TestDelay::Describe(), &TestDelay::Make);
    r.Register(TestNanAfter::Describe(), &TestNanAfter::Make);
    return r;
  }();
  return registry;
}

// A loaded diagram and a finished run of it.
struct RunResult {
  LoadedDiagram loaded;
  MemorySink sink;
  long major_steps = 0;

  int Col(const std::string& name) const {
    const int c = sink.FindColumn(name);
    EXPECT_GE(c, 0) << "no logged column " << name;
    return c;
  }
  double At(size_t row, const std::string& name) const {
    return sink.value(row, static_cast<size_t>(Col(name)));
  }
};

LoadedDiagram Load(const std::string& yaml) {
  try {
    return LoadDiagramFromString(yaml, "scheduler_test.yaml", Registry());
  } catch (const InputError& e) {
    ADD_FAILURE() << e.what();
    throw;
  }
}

// Loads and runs; expects success.
void Simulate(const std::string& yaml, RunResult& run, size_t expected_rows = 0) {
  run.loaded = Load(yaml);
  run.sink = MemorySink(expected_rows);
  Simulator sim(*run.loaded.diagram, run.loaded.options);
  sim.SetLog(run.loaded.log_signals, &run.sink);
  sim.Run();
  run.major_steps = sim.num_major_steps();
  EXPECT_EQ(run.sink.failure(), "");
}

// ---------------------------------------------------------------------------
// Continuous integration.

std::string ChainDiagram(const std::string& solver) {
  return R"(file_format: 1
name: chain
t_end: 2
log_dt: 0.01
solver: )" + solver + R"(
blocks:
  u:  {type: step, time: 0, initial: 0, final: 1}
  i1: {type: integrator}
  i2: {type: integrator}
  i3: {type: integrator}
connections:
  - u.y -> i1.u
  - i1.y -> i2.u
  - i2.y -> i3.u
log: [u.y, i1.y, i2.y, i3.y]
)";
}

double CheckChain(const RunResult& run, double tol) {
  double worst = 0.0;
  EXPECT_EQ(run.sink.num_rows(), 201u);
  for (size_t k = 0; k < run.sink.num_rows(); ++k) {
    const double t = run.sink.times()[k];
    EXPECT_EQ(t, static_cast<double>(k) * 0.01) << "row " << k;
    EXPECT_EQ(run.At(k, "u.y[0]"), 1.0);
    EXPECT_NEAR(run.At(k, "i1.y[0]"), t, tol) << "t = " << t;
    EXPECT_NEAR(run.At(k, "i2.y[0]"), t * t / 2.0, tol) << "t = " << t;
    EXPECT_NEAR(run.At(k, "i3.y[0]"), t * t * t / 6.0, tol) << "t = " << t;
    worst = std::max({worst, std::fabs(run.At(k, "i1.y[0]") - t),
                      std::fabs(run.At(k, "i2.y[0]") - t * t / 2.0),
                      std::fabs(run.At(k, "i3.y[0]") - t * t * t / 6.0)});
  }
  ::testing::Test::RecordProperty("max_error", Sci(worst));
  return worst;
}

TEST(SchedulerTest, IntegratorChainIsTPowerNOverNFactorialWithCvode) {
  RunResult run;
  Simulate(ChainDiagram("{type: cvode, method: bdf, rtol: 1e-12, atol: 1e-14}"), run);
  CheckChain(run, 1e-8);
}

TEST(SchedulerTest, IntegratorChainIsTPowerNOverNFactorialWithAdams) {
  RunResult run;
  Simulate(ChainDiagram("{type: cvode, method: adams, rtol: 1e-12, atol: 1e-14}"), run);
  CheckChain(run, 1e-8);
}

TEST(SchedulerTest, IntegratorChainIsExactWithOde4) {
  // The chain is x' = N x + e1 with N nilpotent: its solution is a cubic
  // polynomial, which RK4 reproduces exactly (up to rounding).
  RunResult run;
  Simulate(ChainDiagram("{type: ode4, h: 0.005}"), run);
  CheckChain(run, 1e-13);
}

// ---------------------------------------------------------------------------
// Hit times of two rates.

TEST(SchedulerTest, TwoRatesHitExactlyAtTheUnionOfTheirHitsWithoutDrift) {
  const std::string yaml = R"(file_format: 1
name: two_rates
t_end: 1000
blocks:
  one:  {type: constant, value: 1}
  ramp: {type: integrator}
  z2:   {type: zoh, sample_time: 0.02}
  z5:   {type: zoh, sample_time: 0.05}
connections:
  - one.y -> ramp.u
  - ramp.y -> z2.u
  - ramp.y -> z5.u
log: [ramp.y, z2.y, z5.y]
)";
  RunResult run;
  Simulate(yaml, run, 60001);

  // The hits in hundredths of a second: m is a hit of 0.02 when m % 2 == 0,
  // of 0.05 when m % 5 == 0; they coincide every 0.1 s (m % 10 == 0).
  // 50001 + 20001 - 10001 distinct major steps over [0, 1000].
  std::vector<long> expected;
  for (long m = 0; m <= 100000; ++m)
    if (m % 2 == 0 || m % 5 == 0) expected.push_back(m);
  ASSERT_EQ(expected.size(), 60001u);
  ASSERT_EQ(run.sink.num_rows(), expected.size());
  EXPECT_EQ(run.major_steps, 60001);

  const int ramp = run.Col("ramp.y[0]"), z2 = run.Col("z2.y[0]"), z5 = run.Col("z5.y[0]");
  long hits2 = 0, hits5 = 0;
  for (size_t r = 0; r < expected.size(); ++r) {
    const long m = expected[r];
    const bool hit2 = m % 2 == 0, hit5 = m % 5 == 0;
    const double t = run.sink.times()[r];
    const double t2 = static_cast<double>(m / 2) * 0.02;  // k * Ts from the integer k
    const double t5 = static_cast<double>(m / 5) * 0.05;
    if (hit2 && hit5) {
      // One major step for both rates: its time is one of the two hit
      // times, bit for bit, and the two agree to 1e-12 relative.
      EXPECT_TRUE(t == t2 || t == t5) << "row " << r << " t = " << t;
      EXPECT_LE(std::fabs(t2 - t5), 1e-12 * std::max(1.0, t));
    } else if (hit2) {
      ASSERT_EQ(t, t2) << "row " << r;
    } else {
      ASSERT_EQ(t, t5) << "row " << r;
    }
    if (r > 0) {
      ASSERT_GT(t, run.sink.times()[r - 1]);
    }

    // The ramp is t; each zoh takes the ramp's value at its own hits and
    // holds it otherwise.
    const double x = run.sink.value(r, ramp);
    ASSERT_NEAR(x, t, 1e-8) << "t = " << t;
    if (hit2) {
      ++hits2;
      ASSERT_EQ(run.sink.value(r, z2), x) << "t = " << t;
    } else {
      ASSERT_EQ(run.sink.value(r, z2), run.sink.value(r - 1, z2)) << "t = " << t;
      ASSERT_NE(run.sink.value(r, z2), x) << "t = " << t;
    }
    if (hit5) {
      ++hits5;
      ASSERT_EQ(run.sink.value(r, z5), x) << "t = " << t;
    } else {
      ASSERT_EQ(run.sink.value(r, z5), run.sink.value(r - 1, z5)) << "t = " << t;
      ASSERT_NE(run.sink.value(r, z5), x) << "t = " << t;
    }
  }
  EXPECT_EQ(hits2, 50001);
  EXPECT_EQ(hits5, 20001);
  EXPECT_EQ(run.sink.times().back(), 1000.0);
}

// ---------------------------------------------------------------------------
// The order of a major step (docs/semantics.md, steps 1-4).

TEST(SchedulerTest, OffsetBlocksHoldTheirInitialOutputUntilTheirFirstHit) {
  // ramp = 5 + t. `late` and `dly` run at 0.1 s with offset 0.035; `fast`
  // makes major steps every 0.01 s in between.
  const std::string yaml = R"(file_format: 1
name: offsets
t_end: 0.5
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  one:  {type: constant, value: 1}
  ramp: {type: integrator, initial: 5}
  fast: {type: zoh, sample_time: 0.01}
  late: {type: zoh, sample_time: [0.1, 0.035]}
  dly:  {type: test_delay, sample_time: [0.1, 0.035], initial: 7}
connections:
  - one.y -> ramp.u
  - ramp.y -> fast.u
  - ramp.y -> late.u
  - ramp.y -> dly.u
log: [ramp.y, fast.y, late.y, dly.y]
)";
  RunResult run;
  Simulate(yaml, run);

  // Major steps: k * 0.01 (k = 0..50) and 0.035 + j * 0.1 (j = 0..4).
  std::vector<double> times;
  for (int k = 0; k <= 50; ++k) times.push_back(k * 0.01);
  for (int j = 0; j <= 4; ++j) times.push_back(0.035 + j * 0.1);
  std::sort(times.begin(), times.end());
  ASSERT_EQ(run.sink.num_rows(), times.size());

  double late = 5.0;        // zoh: its output computed once at t = 0, u(0) = 5
  double dly = 7.0;         // delay: its initial state
  double dly_state = 7.0;
  int late_hits = 0;
  for (size_t r = 0; r < times.size(); ++r) {
    const double t = run.sink.times()[r];
    ASSERT_EQ(t, times[r]) << "row " << r;
    const double x = run.At(r, "ramp.y[0]");
    ASSERT_NEAR(x, 5.0 + t, 1e-12);
    // A hit of the offset rate: j = (t - 0.035) / 0.1 an integer.
    const double j = (t - 0.035) / 0.1;
    const bool hit = t >= 0.035 - 1e-12 && std::fabs(j - std::round(j)) < 1e-9;
    if (hit) {
      ++late_hits;
      late = x;               // sampled at its hit
      dly = dly_state;        // output before update ...
      dly_state = x;          // ... then x[k+1] = u[k]
    }
    EXPECT_EQ(run.At(r, "late.y[0]"), late) << "t = " << t;
    EXPECT_EQ(run.At(r, "dly.y[0]"), dly) << "t = " << t;
    if (t < 0.035) {
      EXPECT_EQ(run.At(r, "late.y[0]"), 5.0) << "t = " << t;
      EXPECT_EQ(run.At(r, "dly.y[0]"), 7.0) << "t = " << t;
    }
  }
  EXPECT_EQ(late_hits, 5);
  // The delay's output at its second hit is the ramp at its first.
  const size_t second_hit = std::find(times.begin(), times.end(), 0.035 + 1 * 0.1) - times.begin();
  ASSERT_LT(second_hit, times.size());
  EXPECT_NEAR(run.At(second_hit, "dly.y[0]"), 5.035, 1e-12);
}

TEST(SchedulerTest, IntegratorOfAZohSeesTheHeldValue) {
  // z(t) = integral of zoh(ramp): at t_k = 0.1 k the rectangles sum to
  // 0.1 * sum_{j<k} 0.1 j = 0.005 k (k - 1), not the t^2/2 = 0.005 k^2 of
  // integrating the ramp itself.
  const std::string yaml = R"(file_format: 1
name: held
t_end: 2
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  one:  {type: constant, value: 1}
  ramp: {type: integrator}
  hold: {type: zoh, sample_time: 0.1}
  area: {type: integrator}
connections:
  - one.y -> ramp.u
  - ramp.y -> hold.u
  - hold.y -> area.u
log: [ramp.y, hold.y, area.y]
)";
  RunResult run;
  Simulate(yaml, run);
  ASSERT_EQ(run.sink.num_rows(), 21u);
  for (size_t k = 0; k < 21; ++k) {
    const double kk = static_cast<double>(k);
    EXPECT_EQ(run.sink.times()[k], kk * 0.1);
    EXPECT_NEAR(run.At(k, "hold.y[0]"), 0.1 * kk, 1e-12);
    EXPECT_NEAR(run.At(k, "area.y[0]"), 0.005 * kk * (kk - 1.0), 1e-10) << "k = " << k;
  }
}

// ---------------------------------------------------------------------------
// A continuous LTI plant under a 50 Hz discrete state feedback, against the
// exact ZOH discretisation.
//
//   plant: x1' = x2, x2' = -w2 x1 - c x2 + u     (integrators, gains, sum)
//   law:   u[k] = -(k1 x1(t_k) + k2 x2(t_k)), held over [t_k, t_k+1)
//
// Exactly, x[k+1] = Phi x[k] + Gamma u[k] with Phi = e^{A T} and
// Gamma = int_0^T e^{A s} ds B, both read off
// exp([[A, B], [0, 0]] T) = [[Phi, Gamma], [0, 1]].

constexpr double kW2 = 4.0, kC = 0.4, kK1 = 3.0, kK2 = 1.5, kTs = 0.02, kTEnd = 4.0;

std::string ServoDiagram(const std::string& solver) {
  return R"(file_format: 1
name: zoh_servo
t_end: 4
solver: )" + solver + R"(
blocks:
  x1:     {type: integrator, width: 1, initial: 1}
  x2:     {type: integrator, initial: 0}
  s1:     {type: zoh, sample_time: 0.02}
  s2:     {type: zoh, sample_time: 0.02}
  k1:     {type: gain, k: 3}
  k2:     {type: gain, k: 1.5}
  law:    {type: sum, signs: "--"}
  spring: {type: gain, k: 4}
  damper: {type: gain, k: 0.4}
  accel:  {type: sum, signs: "+--"}
connections:
  - x2.y -> x1.u
  - x1.y -> s1.u
  - x2.y -> s2.u
  - s1.y -> k1.u
  - s2.y -> k2.u
  - k1.y -> law.u0
  - k2.y -> law.u1
  - law.y -> accel.u0
  - x1.y -> spring.u
  - x2.y -> damper.u
  - spring.y -> accel.u1
  - damper.y -> accel.u2
  - accel.y -> x2.u
log: [x1.y, x2.y, law.y]
)";
}

struct ZohReference {
  Eigen::Matrix2d phi;
  Eigen::Vector2d gamma;
};

ZohReference ExactZoh() {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m.topLeftCorner<2, 2>() << 0.0, 1.0, -kW2, -kC;
  m(1, 2) = 1.0;  // B = [0, 1]
  const Eigen::Matrix3d e = (m * kTs).exp();
  return {e.topLeftCorner<2, 2>(), e.topRightCorner<2, 1>()};
}

// The largest error of the run against the exact discretisation, at every
// hit; also checks that the logged u at each hit is the law applied to the
// x logged at the same hit.
double ServoError(const RunResult& run) {
  const ZohReference ref = ExactZoh();
  const Eigen::RowVector2d k(kK1, kK2);
  const size_t hits = static_cast<size_t>(std::lround(kTEnd / kTs)) + 1;
  EXPECT_EQ(run.sink.num_rows(), hits);
  Eigen::Vector2d x(1.0, 0.0);
  double worst = 0.0;
  for (size_t r = 0; r < std::min(hits, run.sink.num_rows()); ++r) {
    EXPECT_EQ(run.sink.times()[r], static_cast<double>(r) * kTs);
    const double x1 = run.At(r, "x1.y[0]"), x2 = run.At(r, "x2.y[0]");
    const double u = run.At(r, "law.y[0]");
    // docs/semantics.md, steps 1-2: the u logged at t_k is computed from the x at
    // t_k (not t_k-1).
    EXPECT_DOUBLE_EQ(u, -(kK1 * x1) - (kK2 * x2)) << "t = " << run.sink.times()[r];
    const double u_exact = -(k * x)(0);
    worst = std::max({worst, std::fabs(x1 - x[0]), std::fabs(x2 - x[1]),
                      std::fabs(u - u_exact)});
    x = ref.phi * x + ref.gamma * u_exact;
  }
  return worst;
}

TEST(SchedulerTest, ExactZohReferenceDiffersFromTheContinuousLoop) {
  // The reference must be able to tell a held input from a continuous one:
  // the continuous loop x' = (A - B K) x drifts away from it by far more
  // than the 1e-8 the simulations are held to.
  const ZohReference ref = ExactZoh();
  Eigen::Matrix2d a_cl;
  a_cl << 0.0, 1.0, -kW2 - kK1, -kC - kK2;
  Eigen::Vector2d x(1.0, 0.0);
  double largest = 0.0;
  for (int k = 1; k <= 200; ++k) {
    x = ref.phi * x - ref.gamma * (kK1 * x[0] + kK2 * x[1]);
    const Eigen::Vector2d xc = (a_cl * (k * kTs)).exp() * Eigen::Vector2d(1.0, 0.0);
    largest = std::max(largest, (x - xc).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest, 1e-3);
}

TEST(SchedulerTest, ZohLoopMatchesExactDiscretisationWithCvodeBdf) {
  RunResult run;
  Simulate(ServoDiagram("{type: cvode, method: bdf, rtol: 1e-12, atol: 1e-14}"), run);
  const double err = ServoError(run);
  EXPECT_LT(err, 1e-8);
  RecordProperty("max_error", Sci(err));
}

TEST(SchedulerTest, ZohLoopMatchesExactDiscretisationWithCvodeAdams) {
  RunResult run;
  Simulate(ServoDiagram("{type: cvode, method: adams, rtol: 1e-12, atol: 1e-14}"), run);
  const double err = ServoError(run);
  EXPECT_LT(err, 1e-8);
  RecordProperty("max_error", Sci(err));
}

TEST(SchedulerTest, ZohLoopMatchesExactDiscretisationWithOde4) {
  RunResult run;
  Simulate(ServoDiagram("{type: ode4, h: 0.001}"), run);
  const double err = ServoError(run);
  EXPECT_LT(err, 1e-8);
  RecordProperty("max_error", Sci(err));
}

TEST(SchedulerTest, ZohLoopErrorScalesWithTolerance) {
  // Three decades of tolerance buy at least two decades of accuracy through
  // the whole scheduler (restarts at every hit included).
  RunResult loose, tight;
  Simulate(ServoDiagram("{type: cvode, rtol: 1e-6, atol: 1e-8}"), loose);
  Simulate(ServoDiagram("{type: cvode, rtol: 1e-9, atol: 1e-11}"), tight);
  const double loose_err = ServoError(loose), tight_err = ServoError(tight);
  EXPECT_LT(tight_err, loose_err / 100.0) << loose_err << " " << tight_err;
  RecordProperty("loose_error", Sci(loose_err));
  RecordProperty("tight_error", Sci(tight_err));
}

// Every adaptive solver through the whole scheduler, restarted at each of
// the 200 hits (the held u changes at every one), at rtol 1e-10, against
// the exact discretisation. The states are of order 1, so rtol |x|
// dominates the error weight wherever atol is well below 1e-10; atol 1e-12
// keeps it so near the zeros of x1 and x2 too (with atol 1e-8, the
// default, ode15s ends 3.7e-6 off, with 1e-10 2.3e-8).
//
// What is left is each method's own error, added up over 200 restarts
// (docs/solvers.md, "Restarts and the ZOH loop"). ode15s restarts at order
// 1 at every hit and ends 1.0e-8 off with atol 1e-12 and 9.6e-9 with
// 1e-14, whatever the initial step (0, 1e-4 ... 1e-10 s: 9.6e-9 to
// 1.06e-8): it is held to 1e-8 with atol 1e-14. ode23tb, of order 2, ends
// 6.5e-8 to 1.5e-7 off with any atol <= 1e-12 and any initial step: it is
// held to 2e-7, short of the 1e-8 of the others.
struct ZohCase {
  const char* solver;
  const char* yaml;
  double bound = 1e-8;
};
void PrintTo(const ZohCase& c, std::ostream* os) { *os << c.solver; }

class ZohLoopTest : public ::testing::TestWithParam<ZohCase> {};

TEST_P(ZohLoopTest, MatchesExactDiscretisationAtRtol1e10) {
  RunResult run;
  Simulate(ServoDiagram(GetParam().yaml), run);
  const double err = ServoError(run);
  EXPECT_LT(err, GetParam().bound) << GetParam().solver;
  RecordProperty("max_error", Sci(err));
}

const ZohCase kZohCases[] = {
    {"ode45", "{type: ode45, rtol: 1e-10, atol: 1e-12}"},
    {"ode23", "{type: ode23, rtol: 1e-10, atol: 1e-12}"},
    {"ode78", "{type: ode78, rtol: 1e-10, atol: 1e-12}"},
    {"ode15s", "{type: ode15s, rtol: 1e-10, atol: 1e-14}"},
    {"ode113", "{type: ode113, rtol: 1e-10, atol: 1e-12}"},
    {"ode23tb", "{type: ode23tb, rtol: 1e-10, atol: 1e-12}", 2e-7},
    {"auto", "{type: auto, rtol: 1e-10, atol: 1e-12}"},
};
INSTANTIATE_TEST_SUITE_P(Adaptive, ZohLoopTest, ::testing::ValuesIn(kZohCases),
                         [](const auto& info) { return std::string(info.param.solver); });

// ---------------------------------------------------------------------------
// Failures.

TEST(SchedulerTest, NanOutputStopsTheRunNamingTimeAndBlockAndKeepsTheLog) {
  const std::string yaml = R"(file_format: 1
name: nan
t_end: 2
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  src:  {type: test_nan_after, time: 0.5, sample_time: 0.02}
  area: {type: integrator}
connections:
  - src.y -> area.u
log: [src.y, area.y]
)";
  LoadedDiagram loaded = Load(yaml);
  MemorySink sink;
  Simulator sim(*loaded.diagram, loaded.options);
  sim.SetLog(loaded.log_signals, &sink);
  try {
    sim.Run();
    FAIL() << "the run did not fail";
  } catch (const SimulationError& e) {
    // The NaN appears at hit 25 (t = 0.5), before it is logged.
    EXPECT_EQ(e.time(), 25 * 0.02);
    EXPECT_EQ(e.block(), "src");
    EXPECT_NE(e.reason().find("NaN"), std::string::npos) << e.what();
    const std::string what = e.what();
    EXPECT_NE(what.find("t = 0.5 s"), std::string::npos) << what;
    EXPECT_NE(what.find("'src'"), std::string::npos) << what;
    EXPECT_EQ(sink.failure(), what);
  }
  // Every row before the failure is kept: hits 0..24.
  ASSERT_EQ(sink.num_rows(), 25u);
  for (size_t k = 0; k < 25; ++k) {
    const double kk = static_cast<double>(k);
    EXPECT_EQ(sink.times()[k], kk * 0.02);
    EXPECT_EQ(sink.value(k, 0), kk * 0.02);
    // The integral of the held samples: 0.02 * sum_{j<k} 0.02 j.
    EXPECT_NEAR(sink.value(k, 1), 0.0002 * kk * (kk - 1.0), 1e-12);
  }
  EXPECT_FALSE(sim.StepOnce());  // a failed run stays finished
}

TEST(SchedulerTest, DivergingIntegratorStopsTheRunNamingTimeAndBlock) {
  // x' = 1000 x, x(0) = 1: x = e^{1000 t} overflows (and so does its
  // derivative) at t in [ln(DBL_MAX / 1000), ln(DBL_MAX)] / 1000.
  const std::string yaml = R"(file_format: 1
name: diverge
t_end: 1
log_dt: 0.001
blocks:
  x:    {type: integrator, width: 1, initial: 1}
  rate: {type: gain, k: 1000}
connections:
  - x.y -> rate.u
  - rate.y -> x.u
log: [x.y]
)";
  LoadedDiagram loaded = Load(yaml);
  MemorySink sink;
  Simulator sim(*loaded.diagram, loaded.options);
  sim.SetLog(loaded.log_signals, &sink);
  const double dbl_max = std::numeric_limits<double>::max();
  double failed_at = -1.0;
  try {
    sim.Run();
    FAIL() << "the run did not fail";
  } catch (const SimulationError& e) {
    failed_at = e.time();
    EXPECT_GE(e.time(), std::log(dbl_max / 1000.0) / 1000.0 - 1e-3) << e.what();
    EXPECT_LE(e.time(), std::log(dbl_max) / 1000.0) << e.what();
    EXPECT_EQ(e.block(), "x") << e.what();
    EXPECT_NE(std::string(e.what()).find("in block 'x'"), std::string::npos) << e.what();
    EXPECT_EQ(sink.failure(), e.what());
  }
  ASSERT_GT(sink.num_rows(), 600u);
  // Rows at every log time up to the failure, none after it.
  for (size_t k = 0; k < sink.num_rows(); ++k) {
    const double t = sink.times()[k];
    EXPECT_EQ(t, static_cast<double>(k) * 0.001);
    const double exact = std::exp(1000.0 * t);
    EXPECT_NEAR(sink.value(k, 0) / exact, 1.0, 1e-2) << "t = " << t;
  }
  EXPECT_LE(sink.times().back(), failed_at);
  EXPECT_GT(sink.times().back() + 0.001, failed_at - 1e-12);
}

}  // namespace
}  // namespace blockflow
