// rotors: thrust and torques of a plus-frame quadrotor's four rotors
// (docs/paper_blocks.md#mixer), with an optional first-order motor lag.
//
//   omega (4, commanded speeds, rad/s)  ->  U (4: thrust, roll, pitch, yaw), tau (3)
//
//   w_i = Omega_i^2
//   U1 = kT (w1 + w2 + w3 + w4)      U2 = l kT (w4 - w2)
//   U3 = l kT (w3 - w1)              U4 = kM (w2 + w4 - w1 - w3)
//   tau = [U2, U3, U4]
//
// tau_motor = 0 (the default): Omega = omega, stateless, inherited sample
// time, U and tau feed through from omega. tau_motor > 0: continuous, one
// state per rotor (the actual speed),
//   Omega_i' = (omega_i - Omega_i) / tau_motor,   Omega(0) = initial_omega,
// and U, tau are computed from the actual speeds, with no direct
// feedthrough. Whether there is a lag is fixed when the block is made: with
// tau_motor = 0 neither tau_motor nor initial_omega is a parameter in the
// context (as state_space's zero D); with a lag, an override of tau_motor
// must stay > 0. The kernel is blocks/kernels/rotors.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Rotors final : public Block {
 public:
  // initial_omega has 4 values or one (every rotor). Throws
  // std::invalid_argument unless l, kT, kM > 0 and tau_motor >= 0.
  Rotors(std::string name, double l = 0.2, double k_thrust = 2.5e-5, double k_moment = 1.2e-6,
         double tau_motor = 0.0, std::vector<double> initial_omega = {0.0});

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  bool has_motor_lag() const { return tau_motor_ >= 0; }

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDerivatives(const BlockContext& c, double* xdot) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  bool EmitDerivatives(BlockCode& code) const override;

 private:
  int l_, k_thrust_, k_moment_;
  int tau_motor_ = -1, initial_omega_ = -1;  // -1 without a motor lag
};

}  // namespace blockflow
