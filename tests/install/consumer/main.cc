// An installed blockflow, used from C++: a block written here, a built-in
// block, a diagram built and run, and a shipped diagram loaded.
//
// The diagram is a step u = 1 at t = 0 into a first-order lag written as a
// block, x' = a (u - x), x(0) = 0, so that x(t) = 1 - exp(-a t).
#include <cmath>
#include <cstdio>
#include <memory>

#include "blockflow/blocks/register.h"
#include "blockflow/blocks/sources/step.h"
#include "blockflow/engine/block.h"
#include "blockflow/engine/diagram_builder.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace {

using namespace blockflow;

// lag: u -> x, x' = a (u - x); continuous, no direct feedthrough.
class Lag final : public Block {
 public:
  Lag(std::string name, double a) : Block(std::move(name), "lag") {
    a_ = DeclareParameter("a", {a});
    DeclareInputPort("u", 1);
    DeclareOutputPort("x", 1, {});
    DeclareContinuousState(1);
    DeclareSampleTime(SampleTime::Continuous());
  }
  void CalcOutput(const BlockContext& c, int, double* y) const override {
    y[0] = c.continuous_state()[0];
  }
  void CalcDerivatives(const BlockContext& c, double* xdot) const override {
    xdot[0] = c.scalar_parameter(a_) * (c.input(0)[0] - c.continuous_state()[0]);
  }

 private:
  int a_;
};

}  // namespace

int main() {
  const double a = 1.5, t_end = 2.0;
  DiagramBuilder builder;
  builder.AddBlock(std::make_unique<Step>("u", std::vector<double>{0.0}, std::vector<double>{0.0},
                                          std::vector<double>{1.0}));
  builder.AddBlock(std::make_unique<Lag>("lag", a));
  builder.Connect("u.y", "lag.u");
  std::unique_ptr<Diagram> diagram = builder.Build();
  SimulationOptions options;
  options.t_end = t_end;
  Simulator sim(*diagram, options);
  MemorySink sink;
  sim.SetLog({{diagram->FindBlock("lag"), 0}}, &sink);
  sim.Run();
  const double x = sink.value(sink.num_rows() - 1, 0);
  const double expected = 1.0 - std::exp(-a * t_end);
  std::printf("x(%g) = %.9f, expected %.9f\n", sink.times().back(), x, expected);
  if (std::fabs(sink.times().back() - t_end) > 1e-12 || std::fabs(x - expected) > 1e-5) {
    std::printf("FAIL: the lag does not match 1 - exp(-a t)\n");
    return 1;
  }

  const std::string shipped = std::string(BLOCKFLOW_DIAGRAMS) + "/fig3_smc_leso.yaml";
  LoadedDiagram fig3 = LoadDiagram(shipped, BuiltinBlockRegistry());
  std::printf("%s: %d blocks\n", shipped.c_str(), fig3.diagram->num_blocks());
  if (fig3.diagram->num_blocks() != 10) {
    std::printf("FAIL: expected the 10 blocks of Figure 3\n");
    return 1;
  }
  std::printf("ok\n");
  return 0;
}
