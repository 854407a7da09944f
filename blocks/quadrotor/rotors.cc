#include "blockflow/blocks/quadrotor/rotors.h"

#include <stdexcept>
#include <string>

#include "blockflow/blocks/quadrotor/shared_params.h"

namespace blockflow {

namespace {

using quadrotor_params::kArm;
using quadrotor_params::kMoment;
using quadrotor_params::kThrust;

const ParamSpec kTauMotor{.name = "tau_motor",
                          .type = ParamType::kReal,
                          .unit = "s",
                          .default_value = "0",
                          .constraint = Constraint::NonNegative(),
                          .doc = "motor time constant (0: no lag, the speeds follow the command)"};
const ParamSpec kInitialOmega{.name = "initial_omega",
                              .type = ParamType::kVector,
                              .unit = "rad/s",
                              .default_value = "0",
                              .doc = "actual rotor speeds at t = 0 with a lag (4 values or 1)"};

}  // namespace

Rotors::Rotors(std::string name, double l, double k_thrust, double k_moment, double tau_motor,
               std::vector<double> initial_omega)
    : Block(std::move(name), "rotors") {
  l_ = DeclareParameter(kArm, l);
  k_thrust_ = DeclareParameter(kThrust, k_thrust);
  k_moment_ = DeclareParameter(kMoment, k_moment);
  // Without a lag, tau_motor and initial_omega are not parameters of the
  // context; they are checked as if they were.
  CheckedParameter(kTauMotor, {tau_motor});
  initial_omega = CheckedParameter(kInitialOmega, std::move(initial_omega), 4, "(rotors)");
  const int omega = DeclareInputPort("omega", 4);
  const std::vector<int> feedthrough =
      tau_motor > 0.0 ? std::vector<int>{} : std::vector<int>{omega};
  DeclareOutputPort("U", 4, feedthrough);
  DeclareOutputPort("tau", 3, feedthrough);
  if (tau_motor > 0.0) {
    tau_motor_ = DeclareParameter(kTauMotor, tau_motor);
    initial_omega_ = DeclareParameter(kInitialOmega, std::move(initial_omega));
    DeclareContinuousState(4, initial_omega_);
    DeclareSampleTime(SampleTime::Continuous());
  }
}

BlockDescriptor Rotors::Describe() {
  BlockDescriptor d;
  d.type = "rotors";
  d.summary = "Plus-frame rotors: speeds -> thrust and torques, optional motor lag";
  d.equations =
      "U1 = kT sum(w), U2 = l kT (w4 - w2), U3 = l kT (w3 - w1), U4 = kM (w2 + w4 - w1 - w3),\n"
      "w_i = Omega_i^2, tau = [U2, U3, U4]; Omega = omega, or Omega' = (omega - Omega)/tau_motor";
  d.width_rule = WidthRule::kNone;
  d.params = {
      kArm,
      kThrust,
      kMoment,
      kTauMotor,
      kInitialOmega,
  };
  d.inputs = {{.name = "omega", .width = "4", .doc = "commanded rotor speeds, rad/s"}};
  d.outputs = {{.name = "U", .width = "4", .doc = "[thrust (N), roll, pitch, yaw torque (N*m)]"},
               {.name = "tau", .width = "3", .doc = "[U2, U3, U4], the torques on the airframe"}};
  return d;
}

std::unique_ptr<Block> Rotors::Make(const BlockArgs& args) {
  return std::make_unique<Rotors>(args.id(), args.Real(kArm.name), args.Real(kThrust.name),
                                  args.Real(kMoment.name), args.Real(kTauMotor.name),
                                  args.Vector(kInitialOmega.name));
}

void Rotors::CalcOutput(const BlockContext& c, int port, double* y) const {
  const double* speed = has_motor_lag() ? c.continuous_state() : c.input(0);
  const double l = c.scalar_parameter(l_);
  const double k_thrust = c.scalar_parameter(k_thrust_);
  const double k_moment = c.scalar_parameter(k_moment_);
  double w[4];
  for (int i = 0; i < 4; ++i) w[i] = speed[i] * speed[i];
  const double torque[3] = {l * k_thrust * (w[3] - w[1]), l * k_thrust * (w[2] - w[0]),
                            k_moment * (w[1] + w[3] - w[0] - w[2])};
  double* out = y;
  if (port == 0) *out++ = k_thrust * (w[0] + w[1] + w[2] + w[3]);
  for (int i = 0; i < 3; ++i) out[i] = torque[i];
}

void Rotors::CalcDerivatives(const BlockContext& c, double* xdot) const {
  if (!has_motor_lag()) return;
  const double* speed = c.continuous_state();
  const double* command = c.input(0);
  const double tau_motor = c.scalar_parameter(tau_motor_);
  for (int i = 0; i < 4; ++i) xdot[i] = (command[i] - speed[i]) / tau_motor;
}

}  // namespace blockflow
