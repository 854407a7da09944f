#include "blockflow/blocks/quadrotor/quadrotor_attitude.h"

#include <stdexcept>
#include <string>

#include "blockflow/blocks/kernels/quadrotor_attitude.h"
#include "blockflow/engine/block_code.h"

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

void QuadrotorAttitude::CalcOutput(const BlockContext& c, int port, double* y) const {
  kernels::QuadrotorAttitudeOutput(port, c.parameter(ixx_), c.parameter(iyy_), c.parameter(izz_),
                                   c.parameter(inertia_scale_), c.continuous_state(), c.input(kTau),
                                   c.input(kDisturbance), y);
}

void QuadrotorAttitude::CalcDerivatives(const BlockContext& c, double* xdot) const {
  kernels::QuadrotorAttitudeDerivatives(c.parameter(ixx_), c.parameter(iyy_), c.parameter(izz_),
                                        c.parameter(inertia_scale_), c.continuous_state(),
                                        c.input(kTau), c.input(kDisturbance), xdot);
}

std::string QuadrotorAttitude::KernelArguments(const BlockCode& code) const {
  return code.parameter(ixx_) + ", " + code.parameter(iyy_) + ", " + code.parameter(izz_) + ", " +
         code.parameter(inertia_scale_) + ", " + code.state() + ", " + code.input(kTau) + ", " +
         code.input(kDisturbance);
}

namespace {

// The batched calls (engine/rhs_batch.h): the outputs in kPorts (bit q for
// output q; none reads another, so their order does not matter), then the
// derivatives with kDer. item.a is the index of Ixx (Iyy and Izz follow
// it), b that of inertia_scale.
template <int kPorts, bool kDer>
void Batch(const RhsItem* items, int n, double, const double* x, double* xdot) noexcept {
  for (int i = 0; i < n; ++i) {
    const RhsItem& it = items[i];
    const double* const* p = it.p;
    const double* xs = x + it.x;
    for (int q = 0; q < 3; ++q)
      if (kPorts & (1 << q))
        kernels::QuadrotorAttitudeOutput(q, p[it.a], p[it.a + 1], p[it.a + 2], p[it.b], xs, it.in[0], it.in[1],
                                         it.y + 3 * q);
    if constexpr (kDer)
      kernels::QuadrotorAttitudeDerivatives(p[it.a], p[it.a + 1], p[it.a + 2], p[it.b], xs, it.in[0], it.in[1],
                                            xdot + it.x);
  }
}

template <int... kPorts>
constexpr RhsBatchFn kBatches[2][8] = {{&Batch<kPorts, false>...}, {&Batch<kPorts, true>...}};

}  // namespace

RhsBatch QuadrotorAttitude::RhsBatchFor(const BlockContext&, const int* ports, int n, bool derivatives) const {
  if (iyy_ != ixx_ + 1 || izz_ != ixx_ + 2) return {};
  int mask = 0;
  for (int k = 0; k < n; ++k) mask |= 1 << ports[k];
  return {kBatches<0, 1, 2, 3, 4, 5, 6, 7>[derivatives][mask], nullptr, ixx_, inertia_scale_};
}

bool QuadrotorAttitude::EmitOutput(BlockCode& code, int port) const {
  code.UseKernel("blocks/kernels/quadrotor_attitude.h");
  code.Statement("blockflow::kernels::QuadrotorAttitudeOutput(" + BlockCode::Int(port) + ", " +
                 KernelArguments(code) + ", " + code.output(port) + ")");
  return true;
}

bool QuadrotorAttitude::EmitDerivatives(BlockCode& code) const {
  code.UseKernel("blocks/kernels/quadrotor_attitude.h");
  code.Statement("blockflow::kernels::QuadrotorAttitudeDerivatives(" + KernelArguments(code) + ", " +
                 code.derivative() + ")");
  return true;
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
