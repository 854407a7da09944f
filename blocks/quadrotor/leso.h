// leso: linear extended state observer, per channel (docs/paper_blocks.md#leso).
//
//   y (width, measured output), u (width, control applied)
//     ->  z (3*width): z[3i] = z1 (output estimate), z[3i+1] = z2 (its rate),
//                      z[3i+2] = z3 (lumped disturbance) of channel i
//
// Continuous (states z, no direct feedthrough):
//
//   z1' = z2 + 3 w (y - z1),  z2' = z3 + 3 w^2 (y - z1) + b u,  z3' = w^3 (y - z1)
//
// so every pole of the estimation error is at -w (w = omega_o).
//
// Discrete, period T: the current estimator of Miklosovic, Radke and Gao
// (blocks/leso_discrete.h). At hit k
//
//   zbar = Phi z[k-1] + Gamma u[k-1],   z[k] = zbar + Lc (y[k] - zbar_1)
//
// with every error pole at exp(-w T). The output at hit k is z[k]: it feeds
// through from y, not from u. The discrete state is [z[k-1] (3*width),
// u[k-1] (width)]; the update at hit k stores z[k] and the current u.
// z[-1] = initial and u[-1] = 0. The continuous kernel is blocks/kernels/leso.h.
#pragma once

#include <memory>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Leso final : public Block {
 public:
  // omega_o (> 0) and b have 1 or `width` values, `initial` 1 or 3*width.
  // A continuous sample time integrates the observer; a discrete one (a
  // period > 0) makes it the current estimator at that period. Throws
  // std::invalid_argument otherwise.
  Leso(std::string name, std::vector<double> omega_o, std::vector<double> b,
       std::vector<double> initial, int width,
       SampleTime sample_time = SampleTime::Continuous());

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  bool is_discrete() const { return discrete_; }

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDerivatives(const BlockContext& c, double* xdot) const override;
  void CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                          AbstractState* abstract) const override;
  void SetInitialState(const BlockContext& c, double* x0, double* xd0,
                       AbstractState* abstract) const override;
  // Continuous mode only (the discrete estimate is computed at its hits).
  bool EmitOutput(BlockCode& code, int port) const override;
  bool EmitDerivatives(BlockCode& code) const override;

 private:
  // Discrete mode: z[k] from the discrete state and y[k].
  void CalcCurrentEstimate(const BlockContext& c, double* z) const;

  int width_;
  bool discrete_;
  double period_ = 0.0;  // T, discrete mode
  int omega_o_, b_, initial_;
};

}  // namespace blockflow
