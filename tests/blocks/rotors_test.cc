#include "blockflow/blocks/quadrotor/rotors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "block_test_util.h"
#include "blockflow/engine/block_harness.h"

namespace blockflow {
namespace {

using testing::Column;
using testing::FindDiagnostic;
using testing::Load;
using testing::LoadError;

using Vec = std::vector<double>;

constexpr double kL = 0.2, kThrust = 2.5e-5, kMoment = 1.2e-6;

TEST(RotorsTest, RotorsComputeThrustAndTorquesByTheForwardEquations) {
  BlockHarness h(std::make_unique<Rotors>("rotors"));  // Table 1 defaults
  const Vec omega = {400.0, 420.0, 410.0, 430.0};
  h.SetInput("omega", omega);
  Vec w(4);
  for (int i = 0; i < 4; ++i) w[i] = omega[i] * omega[i];
  const Vec expected = {kThrust * (w[0] + w[1] + w[2] + w[3]), kL * kThrust * (w[3] - w[1]),
                        kL * kThrust * (w[2] - w[0]), kMoment * (w[1] + w[3] - w[0] - w[2])};
  const Vec u = h.Output("U");
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(u[i], expected[i], 1e-14 * std::fabs(expected[i]));
  EXPECT_EQ(h.Output("tau"), Vec(u.begin() + 1, u.end()));
}

TEST(RotorsTest, RotorsWithoutLagAreStatelessInheritedAndFeedThrough) {
  Rotors rotors("rotors");
  EXPECT_FALSE(rotors.has_motor_lag());
  EXPECT_EQ(rotors.num_continuous_states(), 0);
  EXPECT_EQ(rotors.sample_time().kind, SampleTime::Kind::kInherited);
  const int omega = rotors.FindInput("omega");
  EXPECT_EQ(rotors.output(rotors.FindOutput("U")).feedthrough, (std::vector<int>{omega}));
  EXPECT_EQ(rotors.output(rotors.FindOutput("tau")).feedthrough, (std::vector<int>{omega}));
  EXPECT_EQ(rotors.FindParameter("tau_motor"), -1);
}

TEST(RotorsTest, RotorsWithLagIntegrateTowardsTheCommandAndOutputTheActualSpeeds) {
  BlockHarness h(std::make_unique<Rotors>("rotors", kL, kThrust, kMoment, 0.05,
                                          Vec{100.0, 200.0, 300.0, 400.0}));
  const Block& rotors = h.block();
  EXPECT_EQ(rotors.num_continuous_states(), 4);
  EXPECT_TRUE(rotors.sample_time().is_continuous());
  EXPECT_TRUE(rotors.output(rotors.FindOutput("U")).feedthrough.empty());
  EXPECT_TRUE(rotors.output(rotors.FindOutput("tau")).feedthrough.empty());
  EXPECT_EQ(h.ContinuousState(), (Vec{100.0, 200.0, 300.0, 400.0}));

  h.SetInput("omega", {500.0, 500.0, 250.0, 0.0});
  const Vec xdot = h.Derivatives();
  const Vec expected = {400.0 / 0.05, 300.0 / 0.05, -50.0 / 0.05, -400.0 / 0.05};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(xdot[i], expected[i], 1e-12 * std::fabs(expected[i]));
  // The outputs follow the actual speeds, not the command.
  BlockHarness instant(std::make_unique<Rotors>("rotors"));
  instant.SetInput("omega", {100.0, 200.0, 300.0, 400.0});
  EXPECT_EQ(h.Output("U"), instant.Output("U"));
  EXPECT_EQ(h.Output("tau"), instant.Output("tau"));
}

// Runs `yaml` and returns, at every major step, the time and the state of
// block `name`.
struct StateTrace {
  std::vector<double> t;
  std::vector<Vec> x;
};
StateTrace TraceState(const std::string& yaml, const std::string& name, MemorySink* sink) {
  LoadedDiagram d = Load(yaml);
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, sink);
  const BlockLayout& l = d.diagram->layout(d.diagram->FindBlock(name));
  StateTrace trace;
  auto record = [&] {
    const auto begin = sim.context().continuous_state().begin() + l.x_offset;
    trace.t.push_back(sim.time());
    trace.x.emplace_back(begin, begin + l.x_size);
  };
  sim.Initialize();
  record();
  while (sim.StepOnce()) record();
  return trace;
}

std::string LaggedRotors(const std::string& initial) {
  return R"(
file_format: 1
t_end: 0.3
log_dt: 0.01
solver: {rtol: 1e-10, atol: 1e-12}
blocks:
  cmd:    {type: step, time: 0, final: [400, 500, 600, 700]}
  rotors: {type: rotors, tau_motor: "50 ms")" + initial + R"(}
connections:
  - cmd.y -> rotors.omega
log: [rotors.U]
)";
}

TEST(RotorsTest, RotorSpeedStepResponseIsOneMinusExpOfMinusTOverTauMotor) {
  const double tau_motor = 0.05;
  const Vec command = {400.0, 500.0, 600.0, 700.0};
  MemorySink log;
  const StateTrace trace = TraceState(LaggedRotors(""), "rotors", &log);
  ASSERT_EQ(trace.t.size(), 31u);
  EXPECT_NEAR(trace.t.back(), 0.3, 1e-12);
  for (size_t k = 0; k < trace.t.size(); ++k) {
    const double response = 1.0 - std::exp(-trace.t[k] / tau_motor);
    double w_sum = 0.0;
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(trace.x[k][i] / command[i], response, 1e-8) << "t = " << trace.t[k];
      w_sum += command[i] * command[i] * response * response;
    }
    // The logged thrust comes from the actual (lagging) speeds.
    EXPECT_NEAR(Column(log, "rotors.U[0]")[k], kThrust * w_sum, 2e-8 * kThrust * w_sum + 1e-12)
        << "t = " << trace.t[k];
  }
}

TEST(RotorsTest, RotorSpeedsStartAtInitialOmegaAndRelaxTowardsTheCommand) {
  const double tau_motor = 0.05;
  const Vec command = {400.0, 500.0, 600.0, 700.0}, initial = {100.0, 0.0, 900.0, 700.0};
  MemorySink log;
  const StateTrace trace =
      TraceState(LaggedRotors(", initial_omega: [100, 0, 900, 700]"), "rotors", &log);
  for (size_t k = 0; k < trace.t.size(); ++k)
    for (int i = 0; i < 4; ++i) {
      const double exact =
          command[i] + (initial[i] - command[i]) * std::exp(-trace.t[k] / tau_motor);
      EXPECT_NEAR(trace.x[k][i], exact, 1e-8 * 900.0) << "t = " << trace.t[k] << " rotor " << i;
    }
}

TEST(RotorsTest, LoaderRejectsANegativeTimeConstantAndAWrongNumberOfInitialSpeeds) {
  auto diagram = [](const std::string& params) {
    return "file_format: 1\nblocks:\n  cmd:    {type: constant, value: [1, 2, 3, 4]}\n"
           "  rotors: {type: rotors, " + params + "}\n"
           "connections:\n  - cmd.y -> rotors.omega\n";
  };
  const InputError e = LoadError(diagram("tau_motor: -0.01"));
  const Diagnostic* d = FindDiagnostic(e, ErrorKind::kOutOfRange);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->loc.line, 4);
  EXPECT_TRUE(FindDiagnostic(LoadError(diagram("tau_motor: 0.02, initial_omega: [1, 2, 3]")),
                             ErrorKind::kWidthMismatch));
  EXPECT_TRUE(FindDiagnostic(LoadError(diagram("kT: \"2 N\"")), ErrorKind::kBadUnit));
  EXPECT_THROW(Rotors("r", kL, kThrust, kMoment, -1.0), std::invalid_argument);
  EXPECT_THROW(Rotors("r", kL, kThrust, kMoment, 0.1, {1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace blockflow
