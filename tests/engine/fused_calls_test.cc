// One call per block per solver evaluation (Block::fuses_rhs_calls,
// CalcRhsCalls): the interpreter makes a block's outputs and derivatives
// that follow one another in the schedule one call, and the run is the
// same as with separate calls.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "blockflow/blocks/continuous/transfer_function.h"
#include "blockflow/blocks/sources/sine.h"
#include "blockflow/engine/diagram_builder.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

// x' = u - x with two outputs, y0 = x and y1 = 2 x; counts its calls.
class TwoOutputLag final : public Block {
 public:
  TwoOutputLag(std::string name, bool fuses) : Block(std::move(name), "two_output_lag"), fuses_(fuses) {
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
  bool fuses_rhs_calls() const override { return fuses_; }
  void CalcRhsCalls(const BlockContext& c, const int* ports, double* const* ys, int n, double* xdot) const override {
    ++fused;
    for (int k = 0; k < n; ++k) ys[k][0] = (ports[k] == 0 ? 1.0 : 2.0) * c.continuous_state()[0];
    if (xdot) xdot[0] = c.input(0)[0] - c.continuous_state()[0];
  }
  mutable long outputs = 0, derivatives = 0, fused = 0;

 private:
  bool fuses_;
};

struct LagRun {
  std::unique_ptr<Diagram> diagram;  // holds the lag, for its counts
  std::vector<double> log;
  long rhs = 0;
  const TwoOutputLag* lag = nullptr;
};

LagRun RunLag(bool fuses) {
  DiagramBuilder b;
  b.AddBlock(std::make_unique<Sine>("src", std::vector<double>{1.0}, std::vector<double>{2.0},
                                    std::vector<double>{0.0}, std::vector<double>{0.0}));
  auto lag = std::make_unique<TwoOutputLag>("lag", fuses);
  const TwoOutputLag* raw = lag.get();
  b.AddBlock(std::move(lag));
  // Two integrators 1/s.
  for (const char* name : {"i0", "i1"})
    b.AddBlock(std::make_unique<TransferFunction>(name, std::vector<double>{1.0}, std::vector<double>{1.0, 0.0}));
  b.Connect("src", "y", "lag", "u");
  b.Connect("lag", "y0", "i0", "u");
  b.Connect("lag", "y1", "i1", "u");
  std::unique_ptr<Diagram> d = b.Build();
  SimulationOptions options;
  options.t_end = 1.0;
  options.log_dt = 0.1;
  options.solver.type = SolverConfig::Type::kOde4;
  options.solver.h = 1e-3;
  Simulator sim(*d, options);
  MemorySink sink;
  sim.SetLog({{d->FindBlock("i0"), 0}, {d->FindBlock("i1"), 0}}, &sink);
  sim.Run();
  const long rhs = sim.solver_stats().rhs_evaluations;
  return {std::move(d), sink.values(), rhs, raw};
}

TEST(FusedCallsTest, ABlockThatFusesIsCalledOncePerEvaluationAndRunsTheSame) {
  const LagRun separate = RunLag(false), fused = RunLag(true);
  ASSERT_GT(separate.rhs, 0);
  EXPECT_EQ(separate.log, fused.log);
  EXPECT_EQ(separate.lag->fused, 0);
  EXPECT_EQ(fused.lag->fused, fused.rhs);
  // Separately, both outputs and the derivatives at every evaluation; fused,
  // none of them there (the outputs still at major steps).
  EXPECT_EQ(separate.lag->derivatives, separate.rhs);
  EXPECT_EQ(fused.lag->derivatives, 0);
  EXPECT_GE(separate.lag->outputs, 2 * separate.rhs);
  EXPECT_LT(fused.lag->outputs, fused.rhs);
}

}  // namespace
}  // namespace blockflow
