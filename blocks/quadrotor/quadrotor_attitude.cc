#include "blockflow/blocks/quadrotor/quadrotor_attitude.h"

#include <stdexcept>
#include <string>

namespace blockflow {

namespace {
constexpr int kTau = 0, kDisturbance = 1;  // inputs
constexpr int kRates = 1, kAccel = 2;      // outputs (angles is 0)

// `v` as three values (one is broadcast); throws unless it has 1 or 3.
std::vector<double> PerAxis(std::vector<double> v, const char* name) {
  if (v.size() == 1) v.assign(3, v[0]);
  if (v.size() != 3)
    throw std::invalid_argument(std::string(name) + " must have 1 or 3 values (roll, pitch, yaw)");
  return v;
}
}  // namespace

QuadrotorAttitude::QuadrotorAttitude(std::string name, double ixx, double iyy, double izz,
                                     std::vector<double> initial_angles,
                                     std::vector<double> initial_rates,
                                     std::vector<double> inertia_scale)
    : Block(std::move(name), "quadrotor_attitude") {
  if (!(ixx > 0.0 && iyy > 0.0 && izz > 0.0))
    throw std::invalid_argument("Ixx, Iyy and Izz must be > 0");
  inertia_scale = PerAxis(std::move(inertia_scale), "inertia_scale");
  for (double s : inertia_scale)
    if (!(s > 0.0)) throw std::invalid_argument("inertia_scale must be > 0");
  ixx_ = DeclareParameter("Ixx", {ixx});
  iyy_ = DeclareParameter("Iyy", {iyy});
  izz_ = DeclareParameter("Izz", {izz});
  initial_angles_ =
      DeclareParameter("initial_angles", PerAxis(std::move(initial_angles), "initial_angles"));
  initial_rates_ =
      DeclareParameter("initial_rates", PerAxis(std::move(initial_rates), "initial_rates"));
  inertia_scale_ = DeclareParameter("inertia_scale", std::move(inertia_scale));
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
      {"Ixx", ParamType::kReal, "kg*m^2", "0.094", false, Constraint::Positive(), {},
       "nominal roll inertia"},
      {"Iyy", ParamType::kReal, "kg*m^2", "0.094", false, Constraint::Positive(), {},
       "nominal pitch inertia"},
      {"Izz", ParamType::kReal, "kg*m^2", "0.086", false, Constraint::Positive(), {},
       "nominal yaw inertia"},
      {"initial_angles", ParamType::kVector, "rad", "0", false, {}, {},
       "[phi, theta, psi] at t = 0 (3 values or 1)"},
      {"initial_rates", ParamType::kVector, "rad/s", "0", false, {}, {},
       "their derivatives at t = 0 (3 values or 1)"},
      {"inertia_scale", ParamType::kVector, "", "1", false, Constraint::Positive(), {},
       "true inertia / nominal, per axis (3 values or 1)"},
  };
  d.inputs = {{"tau", "3", false, "torques [roll, pitch, yaw], N*m"},
              {"d", "3", true,
               "lumped disturbance as angular acceleration, rad/s^2 (zero when unconnected)"}};
  d.outputs = {{"angles", "3", false, "[phi, theta, psi]"},
               {"rates", "3", false, "[phi', theta', psi']"},
               {"accel", "3", false, "[phi'', theta'', psi''], feeds through from tau and d"}};
  return d;
}

std::unique_ptr<Block> QuadrotorAttitude::Make(const BlockArgs& args) {
  auto per_axis = [&](const char* name) {
    std::vector<double> v = args.Vector(name);
    if (v.size() != 1 && v.size() != 3)
      args.Fail(name, ErrorKind::kWidthMismatch,
                "has " + std::to_string(v.size()) + " values, expected 1 or 3 (roll, pitch, yaw)");
    return v;
  };
  return std::make_unique<QuadrotorAttitude>(args.id(), args.Real("Ixx"), args.Real("Iyy"),
                                             args.Real("Izz"), per_axis("initial_angles"),
                                             per_axis("initial_rates"), per_axis("inertia_scale"));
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
