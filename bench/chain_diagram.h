// The chain of first-order lags of the scaling benchmarks, built in C++:
//
//   src (step at 0) -> hold (zoh, 50 Hz) -> tf_1 -> tf_2 -> ... -> tf_N
//
// each tf_i the transfer function 1/(s+1); N + 2 blocks.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blockflow/blocks/sources/step.h"
#include "blockflow/blocks/continuous/transfer_function.h"
#include "blockflow/blocks/discrete/zoh.h"
#include "blockflow/engine/diagram_builder.h"

namespace blockflow::bench {

inline constexpr double kChainHold = 0.02;  // the hold's period

inline std::unique_ptr<Diagram> BuildChain(int n) {
  DiagramBuilder builder;
  builder.AddBlock(std::make_unique<Step>("src", std::vector<double>{0.0},
                                          std::vector<double>{0.0}, std::vector<double>{1.0}));
  builder.AddBlock(std::make_unique<Zoh>("hold", 1, SampleTime::Discrete(kChainHold)));
  builder.Connect("src", "y", "hold", "u");
  std::string previous = "hold";
  for (int i = 1; i <= n; ++i) {
    std::string name = "tf_" + std::to_string(i);
    builder.AddBlock(std::make_unique<TransferFunction>(name, std::vector<double>{1.0},
                                                        std::vector<double>{1.0, 1.0}));
    builder.Connect(previous, "y", name, "u");
    previous = std::move(name);
  }
  return builder.Build();
}

// The same chain as YAML text, for the loader.
inline std::string ChainYaml(int n) {
  std::string y =
      "file_format: 1\n"
      "name: chain\n"
      "t_end: 1\n"
      "solver: {type: ode4, h: 1e-3}\n"
      "blocks:\n"
      "  src: {type: step, time: 0, initial: 0, final: 1}\n"
      "  hold: {type: zoh, sample_time: 0.02}\n";
  for (int i = 1; i <= n; ++i)
    y += "  tf_" + std::to_string(i) + ": {type: transfer_function, num: [1], den: [1, 1]}\n";
  y += "connections:\n  - src.y -> hold.u\n  - hold.y -> tf_1.u\n";
  for (int i = 2; i <= n; ++i)
    y += "  - tf_" + std::to_string(i - 1) + ".y -> tf_" + std::to_string(i) + ".u\n";
  y += "log: [tf_" + std::to_string(n) + ".y]\n";
  return y;
}

}  // namespace blockflow::bench
