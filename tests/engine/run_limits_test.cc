// What a run refuses before it starts (periods, major steps, solver memory,
// constant sources, parameter rules), what it always writes (the row at
// t_end), and how it stops on request (engine/interrupt.h).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <string>
#include <vector>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/study/batch.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

LoadedDiagram Load(const std::string& yaml) {
  return LoadDiagramFromString(yaml, "run_limits_test.yaml", BuiltinBlockRegistry());
}

// The load fails; returns its first diagnostic.
Diagnostic LoadError(const std::string& yaml) {
  try {
    Load(yaml);
  } catch (const InputError& e) {
    return e.diagnostics().at(0);
  }
  ADD_FAILURE() << "the diagram loaded";
  return {};
}

const char* kLag =
    "file_format: 1\n"
    "t_end: 1\n"
    "blocks:\n"
    "  one: {type: constant, value: 1}\n"
    "  lag: {type: transfer_function, num: [1], den: [0.1, 1]}\n"
    "connections: [one.y -> lag.u]\n"
    "log: [lag.y]\n";

TEST(RunLimitsTest, TheRowAtTEndIsLoggedWhenLogDtDoesNotDivideIt) {
  LoadedDiagram d = Load(std::string(kLag) + "log_dt: 0.3\n");
  MemorySink sink;
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &sink);
  sim.Run();
  const std::vector<double> expected = {0.0, 0.3, 0.6, 0.9, 1.0};
  ASSERT_EQ(sink.times().size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(sink.times()[i], expected[i], 1e-12);
  // And the last value is the lag's at t = 1: 1 - exp(-10).
  EXPECT_NEAR(sink.value(4, 0), 1.0 - std::exp(-10.0), 1e-6);
}

TEST(RunLimitsTest, ALogDtBelowTheHitToleranceIsBadInputAtItsPlace) {
  Diagnostic d = LoadError(std::string(kLag) + "log_dt: 1e-300\n");
  EXPECT_EQ(d.kind, ErrorKind::kOutOfRange);
  EXPECT_EQ(d.loc.line, 8);
  EXPECT_NE(d.message.find("log_dt 1e-300 s is below 1e-10 s"), std::string::npos) << d.message;
}

TEST(RunLimitsTest, APeriodThatWouldMakeTooManyMajorStepsIsRefusedWithTheCount) {
  Diagnostic d = LoadError(
      "file_format: 1\n"
      "t_end: 10000\n"
      "blocks:\n"
      "  one: {type: constant, value: 1}\n"
      "  hold: {type: zoh, sample_time: 1e-6}\n"
      "connections: [one.y -> hold.u]\n");
  EXPECT_EQ(d.kind, ErrorKind::kSampleTime);
  EXPECT_EQ(d.loc.line, 5);
  EXPECT_NE(d.message.find("would make 1e+10 major steps"), std::string::npos) << d.message;
}

TEST(RunLimitsTest, APeriodBelowTheHitToleranceIsRefused) {
  Diagnostic d = LoadError(
      "file_format: 1\n"
      "t_end: 1\n"
      "blocks:\n"
      "  one: {type: constant, value: 1}\n"
      "  hold: {type: zoh, sample_time: 1e-15}\n"
      "connections: [one.y -> hold.u]\n");
  EXPECT_EQ(d.kind, ErrorKind::kSampleTime);
  EXPECT_NE(d.message.find("could not be told apart"), std::string::npos) << d.message;
}

TEST(RunLimitsTest, CvodeWithTooManyStatesForItsDenseMatrixSaysWhyAndWhatToUse) {
  const std::string diagram =
      "file_format: 1\n"
      "t_end: 1\n"
      "blocks:\n"
      "  many: {type: integrator, width: 20000}\n"
      "  decay: {type: gain, k: -1}\n"
      "connections: [many.y -> decay.u, decay.y -> many.u]\n";
  for (const char* implicit : {"cvode", "ode15s", "ode113", "ode23tb"}) {
    Diagnostic d = LoadError(diagram + "solver: {type: " + implicit + "}\n");
    EXPECT_EQ(d.kind, ErrorKind::kOutOfRange) << implicit;
    EXPECT_NE(d.message.find("dense N x N matrix: 20000 continuous states need 3.2 GB"), std::string::npos)
        << d.message;
    EXPECT_NE(d.message.find("type: ode4"), std::string::npos) << d.message;
  }
  // The same with an explicit solver loads, and so does auto (the
  // default), which then never switches to ode15s.
  EXPECT_NO_THROW(Load(diagram + "solver: {type: ode4, h: 0.1}\n"));
  EXPECT_NO_THROW(Load(diagram));
}

TEST(RunLimitsTest, AMaxNumStepsBeyondItsRangeIsBadInputNotUndefinedBehaviour) {
  Diagnostic d = LoadError(std::string(kLag) + "solver: {max_num_steps: 1e300}\n");
  EXPECT_EQ(d.kind, ErrorKind::kOutOfRange);
  EXPECT_NE(d.message.find("max_num_steps: must be a whole number in [1, 2147483647], got 1e+300"),
            std::string::npos)
      << d.message;
  EXPECT_EQ(LoadError(std::string(kLag) + "solver: {max_num_steps: 2.5}\n").kind, ErrorKind::kOutOfRange);
}

TEST(RunLimitsTest, ATimeVaryingSourceThatWouldBeConstantIsRefused) {
  for (const char* st : {"inherited", "constant"}) {
    Diagnostic d = LoadError(
        "file_format: 1\n"
        "blocks:\n"
        "  ref: {type: step, time: 1, final: 2, sample_time: " + std::string(st) + "}\n"
        "  hold: {type: zoh, sample_time: 0.1}\n"
        "connections: [ref.y -> hold.u]\n");
    EXPECT_EQ(d.kind, ErrorKind::kSampleTime) << st;
    EXPECT_EQ(d.loc.line, 3) << st;
    EXPECT_NE(d.message.find("changes with time"), std::string::npos) << d.message;
  }
}

TEST(RunLimitsTest, ContextParametersKeepTheirDescriptorsRules) {
  LoadedDiagram d = Load(
      "file_format: 1\n"
      "blocks:\n"
      "  noise: {type: uniform_noise, amplitude: 1, seed: 3, sample_time: 0.1}\n"
      "  hold: {type: zoh, sample_time: 0.1}\n"
      "connections: [noise.y -> hold.u]\n");
  std::unique_ptr<Context> c = d.diagram->CreateContext();
  const int b = d.diagram->FindBlock("noise");
  const int seed = d.diagram->block(b).FindParameter("seed");
  ASSERT_GE(seed, 0);
  EXPECT_NO_THROW(c->SetParameterElement(b, seed, 0, 7));
  for (double bad : {2.5, -1.0, 4294967296.0, std::nan("")}) {
    try {
      c->SetParameterElement(b, seed, 0, bad);
      ADD_FAILURE() << "seed " << bad << " was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("noise.seed"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(c->parameter(b, seed)[0], 7.0);  // a refused value changes nothing
}

// A sink that asks the run to stop after `after` rows, as Ctrl-C would.
class StopAfter final : public LogSink {
 public:
  explicit StopAfter(int after) : after_(after) {}
  void Begin(const std::vector<std::string>&) override {}
  void Record(double t, const double*, int) override {
    times.push_back(t);
    if (static_cast<int>(times.size()) == after_) RequestInterrupt(SIGINT);
  }
  void Finish(std::string_view failure) override { last_line = failure; }
  std::vector<double> times;
  std::string last_line;

 private:
  int after_;
};

TEST(RunLimitsTest, ARequestToStopEndsTheRunAfterTheRowInProgress) {
  LoadedDiagram d = Load(std::string(kLag) + "log_dt: 0.1\n");
  StopAfter sink(4);
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &sink);
  try {
    sim.Run();
    ADD_FAILURE() << "the run was not interrupted";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGINT);
    EXPECT_NEAR(e.time(), 0.3, 1e-12);
  }
  ClearInterrupt();
  EXPECT_EQ(sink.times.size(), 4u);
  EXPECT_EQ(sink.last_line, "interrupted by SIGINT at t = 0.3 s");
  EXPECT_EQ(InterruptExitCode(SIGINT), 130);
  EXPECT_EQ(InterruptExitCode(SIGTERM), 143);
}

TEST(RunLimitsTest, ABatchStopsOnRequestAndKeepsItsFinishedRuns) {
  LoadedDiagram d = Load(kLag);
  BatchRunner::Options o;
  o.threads = 1;
  o.simulation = d.options;
  o.log = d.log_signals;
  BatchRunner runner(*d.diagram, o);
  auto setup = [](size_t index, Context&) {
    if (index == 3) RequestInterrupt(SIGTERM);
  };
  std::vector<RunOutcome> runs = runner.Run(0, 10, setup, nullptr);
  ClearInterrupt();
  ASSERT_EQ(runs.size(), 10u);
  for (size_t i = 0; i < 3; ++i) EXPECT_TRUE(runs[i].ok) << i;
  for (size_t i = 3; i < 10; ++i) {
    EXPECT_FALSE(runs[i].ok) << i;
    EXPECT_TRUE(runs[i].interrupted) << i;
  }
  EXPECT_NE(runs[3].failure.find("interrupted by SIGTERM"), std::string::npos) << runs[3].failure;
}

TEST(RunLimitsTest, ABatchWithProgressReportingEndsWhenItIsInterrupted) {
  LoadedDiagram d = Load(kLag);
  BatchRunner::Options o;
  o.threads = 2;
  o.simulation = d.options;
  o.progress_interval = 0.01;
  BatchRunner runner(*d.diagram, o);
  int reports = 0;
  std::vector<RunOutcome> runs =
      runner.Run(0, 50, [](size_t index, Context&) { if (index == 5) RequestInterrupt(SIGINT); }, nullptr,
                 [&](const BatchProgress&) { ++reports; });
  ClearInterrupt();
  size_t interrupted = 0;
  for (const RunOutcome& r : runs) interrupted += r.interrupted;
  EXPECT_GE(interrupted, 40u);
  EXPECT_GE(reports, 1);
}

// Outside a run (loading, writing) nothing looks at the record of a
// signal, so the handler ends the program as if it had none; inside one
// the signal is recorded for the scheduler. Each case in a child process.
int ChildStatus(bool in_scope, int signal) {
  const pid_t pid = fork();
  if (pid == 0) {
    InstallInterruptHandlers();
    if (in_scope) {
      InterruptibleScope scope;
      raise(signal);
      _exit(InterruptSignal() == signal ? 42 : 1);
    }
    raise(signal);
    _exit(0);  // not reached when the signal ends the program
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST(RunLimitsTest, ASignalOutsideARunEndsTheProgramAtOnce) {
  for (int signal : {SIGINT, SIGTERM}) {
    const int status = ChildStatus(/* in_scope = */ false, signal);
    EXPECT_TRUE(WIFSIGNALED(status)) << signal;
    if (WIFSIGNALED(status)) EXPECT_EQ(WTERMSIG(status), signal);
  }
}

TEST(RunLimitsTest, ASignalInsideARunIsRecordedForTheScheduler) {
  for (int signal : {SIGINT, SIGTERM}) {
    const int status = ChildStatus(/* in_scope = */ true, signal);
    ASSERT_TRUE(WIFEXITED(status)) << signal;
    EXPECT_EQ(WEXITSTATUS(status), 42) << signal;
  }
}

}  // namespace
}  // namespace blockflow
