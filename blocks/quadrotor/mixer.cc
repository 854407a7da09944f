#include "blockflow/blocks/quadrotor/mixer.h"

#include <cmath>
#include <stdexcept>

#include "blockflow/blocks/quadrotor/shared_params.h"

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
  const double* u = c.input(0);
  const double l = c.scalar_parameter(l_);
  const double k_thrust = c.scalar_parameter(k_thrust_);
  const double k_moment = c.scalar_parameter(k_moment_);
  const double omega_min = c.scalar_parameter(omega_min_);
  const double omega_max = c.scalar_parameter(omega_max_);
  const double s = u[0] / k_thrust, a = u[1] / (l * k_thrust), b = u[2] / (l * k_thrust);
  const double yaw = u[3] / k_moment;
  const double even = 0.5 * (s + yaw);  // w2 + w4
  const double odd = 0.5 * (s - yaw);   // w1 + w3
  const double w[4] = {0.5 * (odd - b), 0.5 * (even - a), 0.5 * (odd + b), 0.5 * (even + a)};
  // Tested against the limits' squares; a clamped rotor gets the limit itself.
  const double w_min = omega_min * omega_min, w_max = omega_max * omega_max;
  for (int i = 0; i < 4; ++i)
    omega[i] = w[i] <= w_min ? omega_min : w[i] >= w_max ? omega_max : std::sqrt(w[i]);
}

}  // namespace blockflow
