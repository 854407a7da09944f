// Builds and runs a diagram from C++, without YAML: a mass-spring-damper
// x'' = (u - c x' - k x) / m under a 100 Hz proportional law, logged to
// standard output as CSV.
//
//   build/bin/example_build_in_cpp > out/msd.csv
#include <iostream>
#include <memory>

#include "blockflow/blocks/math/gain.h"
#include "blockflow/blocks/continuous/integrator.h"
#include "blockflow/blocks/sources/step.h"
#include "blockflow/blocks/math/sum.h"
#include "blockflow/blocks/discrete/zoh.h"
#include "blockflow/engine/diagram_builder.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

int main() {
  using namespace blockflow;
  const double m = 1.0, c = 0.4, k = 4.0, kp = 10.0;

  DiagramBuilder builder;
  builder.AddBlock(std::make_unique<Step>("ref", std::vector<double>{0.5}, std::vector<double>{0.0},
                                          std::vector<double>{1.0}));
  builder.AddBlock(std::make_unique<Sum>("error", "+-", 1));
  builder.AddBlock(std::make_unique<Zoh>("sample", 1, SampleTime::Discrete(0.01)));
  builder.AddBlock(std::make_unique<Gain>("law", std::vector<double>{kp}, 1));
  builder.AddBlock(std::make_unique<Sum>("forces", "+--", 1));
  builder.AddBlock(std::make_unique<Gain>("damping", std::vector<double>{c}, 1));
  builder.AddBlock(std::make_unique<Gain>("spring", std::vector<double>{k}, 1));
  builder.AddBlock(std::make_unique<Gain>("inv_mass", std::vector<double>{1.0 / m}, 1));
  const double inf = std::numeric_limits<double>::infinity();
  auto* velocity = builder.AddBlock(std::make_unique<Integrator>(
      "velocity", std::vector<double>{0.0}, std::vector<double>{-inf}, std::vector<double>{inf}));
  auto* position = builder.AddBlock(std::make_unique<Integrator>(
      "position", std::vector<double>{0.0}, std::vector<double>{-inf}, std::vector<double>{inf}));
  (void)velocity;
  (void)position;

  builder.Connect("ref.y", "error.u0");
  builder.Connect("position.y", "error.u1");
  builder.Connect("error.y", "sample.u");
  builder.Connect("sample.y", "law.u");
  builder.Connect("law.y", "forces.u0");
  builder.Connect("velocity.y", "damping.u");
  builder.Connect("damping.y", "forces.u1");
  builder.Connect("position.y", "spring.u");
  builder.Connect("spring.y", "forces.u2");
  builder.Connect("forces.y", "inv_mass.u");
  builder.Connect("inv_mass.y", "velocity.u");
  builder.Connect("velocity.y", "position.u");

  std::unique_ptr<Diagram> diagram = builder.Build();  // throws InputError listing every problem
  SimulationOptions options;
  options.t_end = 5.0;
  Simulator sim(*diagram, options);
  CsvSink sink("-");
  sim.SetLog({{diagram->FindBlock("position"), 0}, {diagram->FindBlock("law"), 0}}, &sink);
  sim.Run();
  return 0;
}
