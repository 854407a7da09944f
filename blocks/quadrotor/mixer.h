// mixer: rotor allocation of a plus-frame quadrotor (docs/paper_blocks.md#mixer, paper eq. 3).
//
//   U (4: thrust, roll, pitch, yaw torque)  ->  omega (4, rad/s), direct feedthrough
//
// Rotor i has speed Omega_i and w_i = Omega_i^2; the mixer inverts
//
//   U1 = kT (w1 + w2 + w3 + w4)      U2 = l kT (w4 - w2)
//   U3 = l kT (w3 - w1)              U4 = kM (w2 + w4 - w1 - w3)
//
// in closed form: with S = U1/kT, A = U2/(l kT), B = U3/(l kT), C = U4/kM,
//   w4 = ((S + C)/2 + A)/2,  w2 = ((S + C)/2 - A)/2,
//   w3 = ((S - C)/2 + B)/2,  w1 = ((S - C)/2 - B)/2,
// clamps each w_i to [omega_min^2, omega_max^2] and outputs Omega_i =
// sqrt(w_i) (exactly omega_min or omega_max for a clamped rotor). Rotors are
// clamped one by one: the others keep their unclamped speeds, so a saturated
// command changes the torques (see `rotors`). Inherited sample time. The
// kernel is blocks/kernels/mixer.h.
#pragma once

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Mixer final : public Block {
 public:
  // Throws std::invalid_argument unless l, kT, kM > 0 and
  // 0 <= omega_min < omega_max.
  Mixer(std::string name, double l = 0.2, double k_thrust = 2.5e-5, double k_moment = 1.2e-6,
        double omega_min = 0.0, double omega_max = 1000.0);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  int l_, k_thrust_, k_moment_, omega_min_, omega_max_;
};

}  // namespace blockflow
