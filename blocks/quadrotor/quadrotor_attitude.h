// quadrotor_attitude: the rigid-body attitude plant (docs/paper_blocks.md#quadrotor_attitude, paper eq. 1).
//
//   tau (3, N*m), d (3, rad/s^2, optional)  ->  angles (3), rates (3), accel (3)
//
//   x = [phi, theta, psi, phidot, thetadot, psidot]
//   phi''   = (Iyy - Izz)/Ixx * theta' psi'   + tau_phi/Ixx   + d_phi
//   theta'' = (Izz - Ixx)/Iyy * phi'   psi'   + tau_theta/Iyy + d_theta
//   psi''   = (Ixx - Iyy)/Izz * phi'   theta' + tau_psi/Izz   + d_psi
//
// with the plant's true inertias I * inertia_scale (per axis), so a
// robustness study varies the plant while controllers keep the nominal I.
// angles = x[0..2] and rates = x[3..5] do not feed through; accel (the
// angular accelerations above) feeds through from tau and d. An unconnected
// d reads zero. Every number, initial states included, is a parameter in the
// context, so a run may override it. The kernel is
// blocks/kernels/quadrotor_attitude.h.
#pragma once

#include <string>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class QuadrotorAttitude final : public Block {
 public:
  // initial_angles, initial_rates and inertia_scale take 3 values or one
  // (used for every axis); throws std::invalid_argument otherwise or when an
  // inertia or a scale is not > 0.
  QuadrotorAttitude(std::string name, double ixx = 0.094, double iyy = 0.094,
                    double izz = 0.086, std::vector<double> initial_angles = {0.0},
                    std::vector<double> initial_rates = {0.0},
                    std::vector<double> inertia_scale = {1.0});

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDerivatives(const BlockContext& c, double* xdot) const override;
  void SetInitialState(const BlockContext& c, double* x0, double* xd0,
                       AbstractState* abstract) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  bool EmitDerivatives(BlockCode& code) const override;
  RhsBatch RhsBatchFor(const BlockContext& c, const int* ports, int n, bool derivatives) const override;

 private:
  // The arguments of its kernel (blocks/kernels/quadrotor_attitude.h)
  // after the port: parameters, state, inputs.
  std::string KernelArguments(const BlockCode& code) const;

  int ixx_, iyy_, izz_, initial_angles_, initial_rates_, inertia_scale_;
};

}  // namespace blockflow
