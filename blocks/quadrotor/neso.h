// neso: nonlinear extended state observer, per channel (docs/paper_blocks.md#neso).
//
//   y (width, measured output), u (width, control applied)
//     ->  z (3*width): z[3i] = z1 (output estimate), z[3i+1] = z2 (its rate),
//                      z[3i+2] = z3 (lumped disturbance) of channel i
//
// Continuous (states z, no direct feedthrough):
//
//   e = z1 - y
//   z1' = z2 - beta1 e
//   z2' = z3 - beta2 fal(e, alpha1, delta) + b0 u
//   z3' =    - beta3 fal(e, alpha2, delta)
//
// Inside |e| <= delta, fal is linear with slope delta^(alpha - 1), so the
// NESO there is a LESO with gains [beta1, beta2 delta^(alpha1-1),
// beta3 delta^(alpha2-1)]. The kernel is blocks/kernels/neso.h.
#pragma once

#include <memory>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

// Han's fal: e / delta^(1-alpha) for |e| <= delta, |e|^alpha sign(e)
// otherwise; continuous at |e| = delta and odd.
double Fal(double e, double alpha, double delta);

struct NesoParameters {
  // Each has 1 or `width` values (one is used for every channel).
  std::vector<double> beta1, beta2, beta3;  // > 0
  std::vector<double> alpha1 = {0.5}, alpha2 = {0.25};  // in [0, 1]
  std::vector<double> delta = {0.01};  // > 0
  std::vector<double> b0;  // nominal input gain
  std::vector<double> initial = {0.0};  // 1 or 3*width values
};

class Neso final : public Block {
 public:
  // Throws std::invalid_argument for wrong sizes or values out of range.
  Neso(std::string name, NesoParameters p, int width);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDerivatives(const BlockContext& c, double* xdot) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  bool EmitDerivatives(BlockCode& code) const override;

 private:
  int width_;
  int beta1_, beta2_, beta3_, alpha1_, alpha2_, delta_, b0_, initial_;
};

}  // namespace blockflow
