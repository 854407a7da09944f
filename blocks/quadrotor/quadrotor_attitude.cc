#include "blockflow/blocks/quadrotor/quadrotor_attitude.h"

#include <stdexcept>
#include <string>

namespace blockflow {

namespace {

const ParamSpec kIxx{.name = "Ixx",
                     .type = ParamType::kReal,
                     .unit = "kg*m^2",
                     .default_value = "0.094",
                     .constraint = Constraint::Positive(),
                     .doc = "nominal roll inertia"};
const ParamSpec kIyy{.name = "Iyy",
                     .type = ParamType::kReal,
                     .unit = "kg*m^2",
                     .default_value = "0.094",
                     .constraint = Constraint::Positive(),
                     .doc = "nominal pitch inertia"};
const ParamSpec kIzz{.name = "Izz",
                     .type = ParamType::kReal,
                     .unit = "kg*m^2",
                     .default_value = "0.086",
                     .constraint = Constraint::Positive(),
                     .doc = "nominal yaw inertia"};
const ParamSpec kInitialAngles{.name = "initial_angles",
                               .type = ParamType::kVector,
                               .unit = "rad",
                               .default_value = "0",
                               .doc = "[phi, theta, psi] at t = 0 (3 values or 1)"};
const ParamSpec kInitialRates{.name = "initial_rates",
                              .type = ParamType::kVector,
                              .unit = "rad/s",
                              .default_value = "0",
                              .doc = "their derivatives at t = 0 (3 values or 1)"};
const ParamSpec kInertiaScale{.name = "inertia_scale",
                              .type = ParamType::kVector,
                              .default_value = "1",
                              .constraint = Constraint::Positive(),
                              .doc = "true inertia / nominal, per axis (3 values or 1)"};

constexpr int kTau = 0, kDisturbance = 1;  // inputs
constexpr int kRates = 1, kAccel = 2;      // outputs (angles is 0)

// What the size 3 of a per-axis parameter is (Block::DeclareParameter).
constexpr const char* kPerAxis = "(roll, pitch, yaw)";

}  // namespace

QuadrotorAttitude::QuadrotorAttitude(std::string name, double ixx, double iyy, double izz,
                                     std::vector<double> initial_angles,
                                     std::vector<double> initial_rates,
                                     std::vector<double> inertia_scale)
    : Block(std::move(name), "quadrotor_attitude") {
  ixx_ = DeclareParameter(kIxx, ixx);
  iyy_ = DeclareParameter(kIyy, iyy);
  izz_ = DeclareParameter(kIzz, izz);
  initial_angles_ = DeclareParameter(kInitialAngles, std::move(initial_angles), 3, kPerAxis);
  initial_rates_ = DeclareParameter(kInitialRates, std::move(initial_rates), 3, kPerAxis);
  inertia_scale_ = DeclareParameter(kInertiaScale, std::move(inertia_scale), 3, kPerAxis);
  const int tau = DeclareInputPort("tau", 3);
  const int d = DeclareInputPort("d", 3, /* optional = */ true);
  DeclareOutputPort("angles", 3, /* feedthrough = */ {});
  DeclareOutputPort("rates", 3, /* feedthrough = */ {});
  DeclareOutputPort("accel", 3, /* feedthrough = */ {tau, d});
  DeclareContinuousState(6);
  DeclareSampleTime(SampleTime::Continuous());
}

BlockDescriptor QuadrotorAttitude::Describe() {
  BlockDescriptor d;
  d.type = "quadrotor_attitude";
  d.summary = "Quadrotor attitude dynamics (paper eq. 1), true inertia I * inertia_scale";
  d.equations =
      "phi''   = (Iyy - Izz)/Ixx theta' psi'  + tau_phi/Ixx   + d_phi\n"
      "theta'' = (Izz - Ixx)/Iyy phi' psi'    + tau_theta/Iyy + d_theta\n"
      "psi''   = (Ixx - Iyy)/Izz phi' theta'  + tau_psi/Izz   + d_psi\n"
      "(each I scaled by inertia_scale); angles = [phi, theta, psi], rates = their derivatives";
  d.width_rule = WidthRule::kNone;
  d.params = {
      kIxx,
      kIyy,
      kIzz,
      kInitialAngles,
      kInitialRates,
      kInertiaScale,
  };
  d.inputs = {{.name = "tau", .width = "3", .doc = "torques [roll, pitch, yaw], N*m"},
              {.name = "d",
               .width = "3",
               .optional = true,
               .doc = "lumped disturbance as angular acceleration, rad/s^2 (zero when "
                      "unconnected)"}};
  d.outputs = {{.name = "angles", .width = "3", .doc = "[phi, theta, psi]"},
               {.name = "rates", .width = "3", .doc = "[phi', theta', psi']"},
               {.name = "accel",
                .width = "3",
                .doc = "[phi'', theta'', psi''], feeds through from tau and d"}};
  return d;
}

std::unique_ptr<Block> QuadrotorAttitude::Make(const BlockArgs& args) {
  return std::make_unique<QuadrotorAttitude>(
      args.id(), args.Real(kIxx.name), args.Real(kIyy.name), args.Real(kIzz.name),
      args.Vector(kInitialAngles.name), args.Vector(kInitialRates.name),
      args.Vector(kInertiaScale.name));
}

void QuadrotorAttitude::CalcAccel(const BlockContext& c, double* a) const {
  const double* rate = c.continuous_state() + 3;
  const double* tau = c.input(kTau);
  const double* dist = c.input(kDisturbance);
  const double* scale = c.parameter(inertia_scale_);
  const double ixx = c.scalar_parameter(ixx_) * scale[0];
  const double iyy = c.scalar_parameter(iyy_) * scale[1];
  const double izz = c.scalar_parameter(izz_) * scale[2];
  const double inv_x = 1.0 / ixx, inv_y = 1.0 / iyy, inv_z = 1.0 / izz;
  a[0] = ((iyy - izz) * rate[1] * rate[2] + tau[0]) * inv_x + dist[0];
  a[1] = ((izz - ixx) * rate[0] * rate[2] + tau[1]) * inv_y + dist[1];
  a[2] = ((ixx - iyy) * rate[0] * rate[1] + tau[2]) * inv_z + dist[2];
}

void QuadrotorAttitude::CalcOutput(const BlockContext& c, int port, double* y) const {
  const double* x = c.continuous_state();
  if (port == kAccel) {
    CalcAccel(c, y);
    return;
  }
  const double* part = port == kRates ? x + 3 : x;
  for (int i = 0; i < 3; ++i) y[i] = part[i];
}

void QuadrotorAttitude::CalcDerivatives(const BlockContext& c, double* xdot) const {
  const double* x = c.continuous_state();
  for (int i = 0; i < 3; ++i) xdot[i] = x[3 + i];
  CalcAccel(c, xdot + 3);
}

void QuadrotorAttitude::SetInitialState(const BlockContext& c, double* x0, double*,
                                        AbstractState*) const {
  const double* angles = c.parameter(initial_angles_);
  const double* rates = c.parameter(initial_rates_);
  for (int i = 0; i < 3; ++i) {
    x0[i] = angles[i];
    x0[3 + i] = rates[i];
  }
}

}  // namespace blockflow
