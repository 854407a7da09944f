#include "blockflow/blocks/quadrotor/rotors.h"

#include <stdexcept>
#include <string>

namespace blockflow {

Rotors::Rotors(std::string name, double l, double k_thrust, double k_moment, double tau_motor,
               std::vector<double> initial_omega)
    : Block(std::move(name), "rotors") {
  if (!(l > 0.0 && k_thrust > 0.0 && k_moment > 0.0))
    throw std::invalid_argument("l, kT and kM must be > 0");
  if (!(tau_motor >= 0.0)) throw std::invalid_argument("tau_motor must be >= 0");
  if (initial_omega.size() == 1) initial_omega.assign(4, initial_omega[0]);
  if (initial_omega.size() != 4)
    throw std::invalid_argument("initial_omega must have 1 or 4 values");
  l_ = DeclareParameter("l", {l});
  k_thrust_ = DeclareParameter("kT", {k_thrust});
  k_moment_ = DeclareParameter("kM", {k_moment});
  const int omega = DeclareInputPort("omega", 4);
  const std::vector<int> feedthrough =
      tau_motor > 0.0 ? std::vector<int>{} : std::vector<int>{omega};
  DeclareOutputPort("U", 4, feedthrough);
  DeclareOutputPort("tau", 3, feedthrough);
  if (tau_motor > 0.0) {
    tau_motor_ = DeclareParameter("tau_motor", {tau_motor});
    initial_omega_ = DeclareParameter("initial_omega", std::move(initial_omega));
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
      {"l", ParamType::kReal, "m", "0.2", false, Constraint::Positive(), {}, "arm length"},
      {"kT", ParamType::kReal, "", "2.5e-5", false, Constraint::Positive(), {},
       "thrust coefficient, N per (rad/s)^2"},
      {"kM", ParamType::kReal, "", "1.2e-6", false, Constraint::Positive(), {},
       "drag moment coefficient, N*m per (rad/s)^2"},
      {"tau_motor", ParamType::kReal, "s", "0", false, Constraint::NonNegative(), {},
       "motor time constant (0: no lag, the speeds follow the command)"},
      {"initial_omega", ParamType::kVector, "rad/s", "0", false, {}, {},
       "actual rotor speeds at t = 0 with a lag (4 values or 1)"},
  };
  d.inputs = {{"omega", "4", false, "commanded rotor speeds, rad/s"}};
  d.outputs = {{"U", "4", false, "[thrust (N), roll, pitch, yaw torque (N*m)]"},
               {"tau", "3", false, "[U2, U3, U4], the torques on the airframe"}};
  return d;
}

std::unique_ptr<Block> Rotors::Make(const BlockArgs& args) {
  std::vector<double> initial_omega = args.Vector("initial_omega");
  if (initial_omega.size() != 1 && initial_omega.size() != 4)
    args.Fail("initial_omega", ErrorKind::kWidthMismatch,
              "has " + std::to_string(initial_omega.size()) + " values, expected 1 or 4 (rotors)");
  return std::make_unique<Rotors>(args.id(), args.Real("l"), args.Real("kT"), args.Real("kM"),
                                  args.Real("tau_motor"), std::move(initial_omega));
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
