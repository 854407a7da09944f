// integrator: x' = u, y = x, with optional limits, reset and an external
// initial condition (Simulink's Integrator).
//
//   u (width) [, reset (1)] [, x0 (width)]  ->  y (width), no direct feedthrough
//
// Continuous. With limits, y = clamp(x, lower, upper); a mode per channel
// says whether x is free or held at a limit (x' = 0). Zero crossings
// (docs/semantics.md): x reaching a limit holds it there, exactly when it
// happens; u changing sign frees it. `reset: rising|falling|either` adds
// the port `reset`: when it crosses zero that way, x is set back to its
// initial condition, `initial` or, with `initial_source: external`, the
// port x0 (read at that instant; x0 does not feed y directly). The kernel
// of y and x' is blocks/kernels/integrator.h; the crossings and modes are
// not compiled.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Integrator final : public Block {
 public:
  enum class Reset { kNone, kRising, kFalling, kEither };
  struct Options {
    Reset reset = Reset::kNone;
    bool external_initial = false;
    bool locate_crossings = true;
  };
  Integrator(std::string name, std::vector<double> initial, std::vector<double> lower,
             std::vector<double> upper, Options options);
  Integrator(std::string name, std::vector<double> initial, std::vector<double> lower,
             std::vector<double> upper)
      : Integrator(std::move(name), std::move(initial), std::move(lower), std::move(upper), Options{}) {}

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDerivatives(const BlockContext& c, double* xdot) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  bool EmitDerivatives(BlockCode& code) const override;
  RhsBatch RhsBatchFor(const BlockContext& c, const int* ports, int n, bool derivatives) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  // Sets x to the initial condition, clamped, and the modes from it.
  void Restart(const BlockContext& c, double* mode, double* x) const;

  int width_;
  int initial_, lower_, upper_;
  Options options_;
  bool limited_ = false;  // a finite limit was given: modes and two functions a channel
  int reset_port_ = -1, x0_port_ = -1;
  int limit_g_ = 0;  // the first limit function (after the reset function)
};

}  // namespace blockflow
