#include "blockflow/blocks/quadrotor/itae.h"

#include <gtest/gtest.h>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

// With constant e and u, J = w1 |e| t^2 / 2 + w2 u^2 t, per channel.
TEST(ItaeTest, ConstantErrorAndControlGiveTheClosedForm) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagramFromString(
      "file_format: 1\nt_end: 4\nsolver: {rtol: 1e-10, atol: 1e-12}\nblocks:\n"
      "  e: {type: constant, value: [-0.5, 2]}\n  u: {type: constant, value: [3, 0]}\n"
      "  cost: {type: itae, w1: 2, w2: 0.1}\n"
      "connections: [e.y -> cost.e, u.y -> cost.u]\n"
      "log: {signals: [cost.J, cost.per_channel], log_dt: 0.5}\n",
      "itae.yaml", registry);
  MemorySink s;
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &s);
  sim.Run();
  for (size_t r = 0; r < s.num_rows(); ++r) {
    const double t = s.times()[r];
    const double j0 = 2 * 0.5 * t * t / 2 + 0.1 * 9 * t, j1 = 2 * 2 * t * t / 2;
    EXPECT_NEAR(s.value(r, 1), j0, 1e-8 * (1 + j0));
    EXPECT_NEAR(s.value(r, 2), j1, 1e-8 * (1 + j1));
    EXPECT_NEAR(s.value(r, 0), j0 + j1, 1e-8 * (1 + j0 + j1));
  }
}

TEST(ItaeTest, ControlIsOptionalAndDefaultsWeighOnlyTheError) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagramFromString(
      "file_format: 1\nt_end: 2\nsolver: {rtol: 1e-10, atol: 1e-12}\nblocks:\n"
      "  e: {type: sine, amplitude: 1, frequency: 0.5}\n  cost: {type: itae}\n"
      "connections: [e.y -> cost.e]\nlog: {signals: [cost.J], log_dt: 1}\n",
      "itae.yaml", registry);
  MemorySink s;
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &s);
  sim.Run();
  // integral_0^1 t |sin(pi t)| dt = 1/pi; integral_0^2 = 1/pi + 3/pi = 4/pi.
  EXPECT_NEAR(s.value(1, 0), 1.0 / M_PI, 1e-7);
  EXPECT_NEAR(s.value(2, 0), 4.0 / M_PI, 1e-7);
}

}  // namespace
}  // namespace blockflow
