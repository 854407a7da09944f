#include "blockflow/blocks/quadrotor/mixer.h"

#include <cmath>
#include <stdexcept>

#include "blockflow/blocks/kernels/mixer.h"
#include "blockflow/blocks/quadrotor/shared_params.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

using quadrotor_params::kArm;
using quadrotor_params::kMoment;
using quadrotor_params::kThrust;

const ParamSpec kOmegaMin{.name = "omega_min",
                          .type = ParamType::kReal,
                          .unit = "rad/s",
                          .default_value = "0",
                          .constraint = Constraint::NonNegative(),
                          .doc = "lowest rotor speed (< omega_max)"};
const ParamSpec kOmegaMax{.name = "omega_max",
                          .type = ParamType::kReal,
                          .unit = "rad/s",
                          .default_value = "1000",
                          .constraint = Constraint::Positive(),
                          .doc = "highest rotor speed"};

}  // namespace

Mixer::Mixer(std::string name, double l, double k_thrust, double k_moment, double omega_min,
             double omega_max)
    : Block(std::move(name), "mixer") {
  l_ = DeclareParameter(kArm, l);
  k_thrust_ = DeclareParameter(kThrust, k_thrust);
  k_moment_ = DeclareParameter(kMoment, k_moment);
  omega_min_ = DeclareParameter(kOmegaMin, omega_min);
  omega_max_ = DeclareParameter(kOmegaMax, omega_max);
  if (!(omega_min < omega_max))
    FailParameter(kOmegaMin, ErrorKind::kOutOfRange, "must be below omega_max");
  const int u = DeclareInputPort("U", 4);
  DeclareOutputPort("omega", 4, /* feedthrough = */ {u});
}

BlockDescriptor Mixer::Describe() {
  BlockDescriptor d;
  d.type = "mixer";
  d.summary = "Plus-frame rotor allocation: [thrust, torques] -> rotor speeds, clamped";
  d.equations =
      "solve U1 = kT sum(w), U2 = l kT (w4 - w2), U3 = l kT (w3 - w1), "
      "U4 = kM (w2 + w4 - w1 - w3) for w;\n"
      "omega_i = sqrt(clamp(w_i, omega_min^2, omega_max^2))";
  d.width_rule = WidthRule::kNone;
  d.params = {
      kArm,
      kThrust,
      kMoment,
      kOmegaMin,
      kOmegaMax,
  };
  d.inputs = {{.name = "U",
               .width = "4",
               .doc = "[thrust U1 (N), roll U2, pitch U3, yaw U4 (N*m)]"}};
  d.outputs = {{.name = "omega", .width = "4", .doc = "rotor speeds [Omega1..Omega4], rad/s"}};
  return d;
}

std::unique_ptr<Block> Mixer::Make(const BlockArgs& args) {
  return std::make_unique<Mixer>(args.id(), args.Real(kArm.name), args.Real(kThrust.name),
                                 args.Real(kMoment.name), args.Real(kOmegaMin.name),
                                 args.Real(kOmegaMax.name));
}

void Mixer::CalcOutput(const BlockContext& c, int, double* omega) const {
  kernels::MixerOutput(c.parameter(l_), c.parameter(k_thrust_), c.parameter(k_moment_),
                       c.parameter(omega_min_), c.parameter(omega_max_), c.input(0), omega);
}

bool Mixer::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/mixer.h");
  code.Statement("blockflow::kernels::MixerOutput(" + code.parameter(l_) + ", " + code.parameter(k_thrust_) +
                 ", " + code.parameter(k_moment_) + ", " + code.parameter(omega_min_) + ", " +
                 code.parameter(omega_max_) + ", " + code.input(0) + ", " + code.output(0) + ")");
  return true;
}

}  // namespace blockflow
