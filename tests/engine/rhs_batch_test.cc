// The interpreter's batched calls (engine/rhs_batch.h): the blocks of a
// run that share a batched function are made by one call of it per solver
// evaluation, and every run is the same, bit for bit, as with each block's
// Calc methods (SimulationOptions::batched_calls = false).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "blockflow/blocks/continuous/transfer_function.h"
#include "blockflow/blocks/register.h"
#include "blockflow/blocks/sources/sine.h"
#include "blockflow/engine/diagram_builder.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

// What the batched function of CountingLag saw.
long batch_calls = 0, batch_items = 0;
int widest_batch = 0;

// x' = u - 2 x, y = 3 x, with a batched form of its derivatives, after its
// output or alone; counts its calls.
class CountingLag final : public Block {
 public:
  explicit CountingLag(std::string name) : Block(std::move(name), "counting_lag") {
    DeclareInputPort("u", 1);
    DeclareOutputPort("y", 1, {});
    DeclareContinuousState(1);
    DeclareSampleTime(SampleTime::Continuous());
  }
  void CalcOutput(const BlockContext& c, int, double* y) const override {
    ++outputs;
    y[0] = 3.0 * c.continuous_state()[0];
  }
  void CalcDerivatives(const BlockContext& c, double* xdot) const override {
    ++derivatives;
    xdot[0] = c.input(0)[0] - 2.0 * c.continuous_state()[0];
  }
  RhsBatch RhsBatchFor(const BlockContext&, const int*, int n, bool derivatives) const override {
    if (!derivatives) return {};
    return {&Batch, nullptr, n};
  }
  mutable long outputs = 0, derivatives = 0;

 private:
  static void Batch(const RhsItem* items, int n, double, const double* x, double* xdot) noexcept {
    ++batch_calls;
    batch_items += n;
    widest_batch = std::max(widest_batch, n);
    for (int i = 0; i < n; ++i) {
      if (items[i].a > 0) items[i].y[0] = 3.0 * x[items[i].x];
      xdot[items[i].x] = items[i].u[0] - 2.0 * x[items[i].x];
    }
  }
};

// Runs `diagram` for 1 s under ode4 at 1 ms, with or without the batched
// calls, logging `log` every 0.1 s; the log's values, and the evaluations.
std::vector<double> RunOde4(const Diagram& diagram, bool batched, const std::vector<PortRef>& log, long* rhs) {
  SimulationOptions options;
  options.t_end = 1.0;
  options.log_dt = 0.1;
  options.solver.type = SolverConfig::Type::kOde4;
  options.solver.h = 1e-3;
  options.batched_calls = batched;
  Simulator sim(diagram, options);
  MemorySink sink;
  sim.SetLog(log, &sink);
  sim.Run();
  *rhs = sim.solver_stats().rhs_evaluations;
  return sink.values();
}

struct LagRun {
  std::unique_ptr<Diagram> diagram;  // holds the lags, for their counts
  std::vector<double> log;
  long rhs = 0;
  std::vector<const CountingLag*> lags;
};

// sine -> lag_1 -> lag_2 -> lag_3, the last logged.
LagRun RunLags(bool batched) {
  DiagramBuilder b;
  b.AddBlock(std::make_unique<Sine>("src", std::vector<double>{1.0}, std::vector<double>{2.0},
                                    std::vector<double>{0.0}, std::vector<double>{0.0}));
  LagRun run;
  std::string previous = "src";
  for (int i = 1; i <= 3; ++i) {
    const std::string name = "lag_" + std::to_string(i);
    auto lag = std::make_unique<CountingLag>(name);
    run.lags.push_back(lag.get());
    b.AddBlock(std::move(lag));
    b.Connect(previous, "y", name, "u");
    previous = name;
  }
  run.diagram = b.Build();
  batch_calls = batch_items = widest_batch = 0;
  run.log = RunOde4(*run.diagram, batched, {{run.diagram->FindBlock("lag_3"), 0}}, &run.rhs);
  return run;
}

TEST(RhsBatchTest, ARunOfBlocksIsOneCallPerEvaluationAndRunsTheSame) {
  const LagRun calls = RunLags(false);
  EXPECT_EQ(batch_calls, 0);
  const LagRun batched = RunLags(true);
  ASSERT_GT(batched.rhs, 0);
  EXPECT_EQ(calls.log, batched.log);
  // The three lags follow one another in the schedule (the last one's
  // derivatives alone: no derivative reads its output): one call of three
  // items per evaluation.
  EXPECT_EQ(batch_calls, batched.rhs);
  EXPECT_EQ(batch_items, 3 * batched.rhs);
  EXPECT_EQ(widest_batch, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(calls.lags[i]->derivatives, calls.rhs);
    if (i < 2) {
      EXPECT_GE(calls.lags[i]->outputs, calls.rhs);
    }
    // Batched, none at the evaluations (the outputs still at major steps).
    EXPECT_EQ(batched.lags[i]->derivatives, 0);
    EXPECT_LT(batched.lags[i]->outputs, batched.rhs);
  }
}

// x' = u - x with two outputs, y0 = x and y1 = 2 x, whose batched form
// makes both outputs and the derivatives; counts its calls.
class TwoOutputLag final : public Block {
 public:
  explicit TwoOutputLag(std::string name) : Block(std::move(name), "two_output_lag") {
    DeclareInputPort("u", 1);
    DeclareOutputPort("y0", 1, {});
    DeclareOutputPort("y1", 1, {});
    DeclareContinuousState(1);
    DeclareSampleTime(SampleTime::Continuous());
  }
  void CalcOutput(const BlockContext& c, int port, double* y) const override {
    ++outputs;
    y[0] = (port == 0 ? 1.0 : 2.0) * c.continuous_state()[0];
  }
  void CalcDerivatives(const BlockContext& c, double* xdot) const override {
    ++derivatives;
    xdot[0] = c.input(0)[0] - c.continuous_state()[0];
  }
  RhsBatch RhsBatchFor(const BlockContext&, const int* ports, int n, bool derivatives) const override {
    // Both outputs, in either order, then the derivatives; nothing else.
    if (n != 2 || ports[0] == ports[1] || !derivatives) return {};
    return {&Batch};
  }
  mutable long outputs = 0, derivatives = 0;

 private:
  static void Batch(const RhsItem* items, int n, double, const double* x, double* xdot) noexcept {
    ++batch_calls;
    batch_items += n;
    for (int i = 0; i < n; ++i) {
      const double xi = x[items[i].x];
      items[i].y[0] = xi;        // y0
      items[i].y[1] = 2.0 * xi;  // y1, right after it
      xdot[items[i].x] = items[i].u[0] - xi;
    }
  }
};

struct TwoOutputRun {
  std::unique_ptr<Diagram> diagram;  // holds the lag, for its counts
  std::vector<double> log;
  long rhs = 0;
  const TwoOutputLag* lag = nullptr;
};

// sine -> lag, its outputs into two integrators 1/s, both logged.
TwoOutputRun RunTwoOutputs(bool batched) {
  DiagramBuilder b;
  b.AddBlock(std::make_unique<Sine>("src", std::vector<double>{1.0}, std::vector<double>{2.0},
                                    std::vector<double>{0.0}, std::vector<double>{0.0}));
  TwoOutputRun run;
  auto lag = std::make_unique<TwoOutputLag>("lag");
  run.lag = lag.get();
  b.AddBlock(std::move(lag));
  for (const char* name : {"i0", "i1"})
    b.AddBlock(std::make_unique<TransferFunction>(name, std::vector<double>{1.0}, std::vector<double>{1.0, 0.0}));
  b.Connect("src", "y", "lag", "u");
  b.Connect("lag", "y0", "i0", "u");
  b.Connect("lag", "y1", "i1", "u");
  run.diagram = b.Build();
  batch_calls = batch_items = 0;
  run.log = RunOde4(*run.diagram, batched, {{run.diagram->FindBlock("i0"), 0}, {run.diagram->FindBlock("i1"), 0}},
                    &run.rhs);
  return run;
}

TEST(RhsBatchTest, ABlocksOutputsAndDerivativesAreOneCallPerEvaluation) {
  const TwoOutputRun calls = RunTwoOutputs(false);
  const TwoOutputRun batched = RunTwoOutputs(true);
  ASSERT_GT(batched.rhs, 0);
  EXPECT_EQ(calls.log, batched.log);
  EXPECT_EQ(batch_calls, batched.rhs);
  EXPECT_EQ(batch_items, batched.rhs);
  EXPECT_EQ(calls.lag->derivatives, calls.rhs);
  EXPECT_GE(calls.lag->outputs, 2 * calls.rhs);
  EXPECT_EQ(batched.lag->derivatives, 0);
  EXPECT_LT(batched.lag->outputs, batched.rhs);
}

std::vector<double> RunYaml(const std::string& yaml, bool batched, long* rhs = nullptr) {
  static const BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d =
      LoadDiagramFromString(yaml, std::string(BLOCKFLOW_TEST_DATA) + "/rhs_batch/parent.yaml", registry);
  d.options.batched_calls = batched;
  Simulator sim(*d.diagram, d.options);
  MemorySink sink;
  sim.SetLog(d.log_signals, &sink);
  sim.Run();
  if (rhs) *rhs = sim.solver_stats().rhs_evaluations;
  return sink.values();
}

void ExpectBatchedIsCalls(const std::string& yaml) {
  long rhs_calls = 0, rhs_batched = 0;
  const std::vector<double> calls = RunYaml(yaml, false, &rhs_calls);
  const std::vector<double> batched = RunYaml(yaml, true, &rhs_batched);
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls, batched);  // bit for bit
  EXPECT_EQ(rhs_calls, rhs_batched);
}

// Every shape of transfer function the interpreter batches: a lag, a
// lead-lag that feeds through, higher orders, two channels; in a feedback
// loop, where a lag's output comes first and its derivatives after the
// rest of the loop, and in a row, where they come together; one channel
// (first-order ones have their own functions) and two.
TEST(RhsBatchTest, TransferFunctionsRunAsTheirCalcMethodsDo) {
  for (const char* solver : {"{type: ode4, h: 1e-3}", "{type: cvode}"})
  for (const char* amplitude : {"1", "[1, 2]"}) {
    SCOPED_TRACE(std::string(solver) + ", amplitude " + amplitude);
    ExpectBatchedIsCalls(std::string("file_format: 1\nt_end: 2\nlog_dt: 0.01\nsolver: ") + solver +
                         "\n"
                         "blocks:\n"
                         "  ref:   {type: sine, amplitude: " + amplitude + ", frequency: 1}\n"
                         "  err:   {type: sum, signs: \"+-\"}\n"
                         "  plant: {type: transfer_function, num: [1], den: [1, 1]}\n"
                         "  lead:  {type: transfer_function, num: [2, 1], den: [1, 3]}\n"
                         "  third: {type: transfer_function, num: [1, 0, 2], den: [1, 2, 3, 4]}\n"
                         "  mix:   {type: transfer_function, num: [1, 1], den: [2, 1, 1]}\n"
                         "  gain0: {type: transfer_function, num: [3], den: [2]}\n"
                         "connections:\n"
                         "  - ref.y -> err.u0\n  - plant.y -> err.u1\n  - err.y -> plant.u\n"
                         "  - plant.y -> lead.u\n  - lead.y -> third.u\n  - third.y -> mix.u\n"
                         "  - mix.y -> gain0.u\n"
                         "log: [plant.y, lead.y, third.y, gain0.y]\n");
  }
}

// Blocks of an enabled subsystem drop out of the batch while it is
// disabled (their states hold) and come back when it is enabled again.
TEST(RhsBatchTest, GatedBlocksLeaveTheBatchAndComeBack) {
  ExpectBatchedIsCalls(
      "file_format: 1\nt_end: 4\nlog_dt: 0.01\nsolver: {type: ode4, h: 1e-3}\n"
      "blocks:\n"
      "  src:  {type: sine, frequency: 1.3}\n"
      "  wave: {type: sine, frequency: 0.5}\n"
      "  pre:  {type: transfer_function, num: [1], den: [1, 1]}\n"
      "  sub:  {type: enabled_subsystem, file: lags.yaml}\n"
      "  post: {type: transfer_function, num: [1], den: [0.5, 1]}\n"
      "connections:\n  - src.y -> pre.u\n  - pre.y -> sub.u\n  - wave.y -> sub.enable\n"
      "  - sub.y -> post.u\n"
      "log: [pre.y, sub.y, post.y]\n");
}

}  // namespace
}  // namespace blockflow
