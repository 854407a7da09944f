#include "blockflow/blocks/quadrotor/rotors.h"

#include <stdexcept>
#include <string>

#include "blockflow/blocks/kernels/rotors.h"
#include "blockflow/blocks/quadrotor/shared_params.h"
#include "blockflow/engine/block_code.h"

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
  kernels::RotorsOutput(port, c.parameter(l_), c.parameter(k_thrust_), c.parameter(k_moment_), speed, y);
}

void Rotors::CalcDerivatives(const BlockContext& c, double* xdot) const {
  if (!has_motor_lag()) return;
  kernels::RotorsDerivatives(c.parameter(tau_motor_), c.input(0), c.continuous_state(), xdot);
}

bool Rotors::EmitOutput(BlockCode& code, int port) const {
  code.UseKernel("blocks/kernels/rotors.h");
  code.Statement("blockflow::kernels::RotorsOutput(" + BlockCode::Int(port) + ", " + code.parameter(l_) + ", " +
                 code.parameter(k_thrust_) + ", " + code.parameter(k_moment_) + ", " +
                 (has_motor_lag() ? code.state() : code.input(0)) + ", " + code.output(port) + ")");
  return true;
}

bool Rotors::EmitDerivatives(BlockCode& code) const {
  if (!has_motor_lag()) return true;  // no state: nothing to compute
  code.UseKernel("blocks/kernels/rotors.h");
  code.Statement("blockflow::kernels::RotorsDerivatives(" + code.parameter(tau_motor_) + ", " + code.input(0) +
                 ", " + code.state() + ", " + code.derivative() + ")");
  return true;
}

}  // namespace blockflow
