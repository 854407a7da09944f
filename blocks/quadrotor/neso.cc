#include "blockflow/blocks/quadrotor/neso.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "blockflow/blocks/quadrotor/shared_params.h"

namespace blockflow {

namespace {

const ParamSpec& kInitial = quadrotor_params::kObserverInitial;

const ParamSpec kBeta1{.name = "beta1",
                       .type = ParamType::kChannels,
                       .required = true,
                       .constraint = Constraint::Positive(),
                       .doc = "gain on e in z1'"};
const ParamSpec kBeta2{.name = "beta2",
                       .type = ParamType::kChannels,
                       .required = true,
                       .constraint = Constraint::Positive(),
                       .doc = "gain on fal(e, alpha1) in z2'"};
const ParamSpec kBeta3{.name = "beta3",
                       .type = ParamType::kChannels,
                       .required = true,
                       .constraint = Constraint::Positive(),
                       .doc = "gain on fal(e, alpha2) in z3'"};
const ParamSpec kAlpha1{.name = "alpha1",
                        .type = ParamType::kChannels,
                        .default_value = "0.5",
                        .constraint = Constraint::Range(0.0, 1.0),
                        .doc = "exponent of fal in z2'"};
const ParamSpec kAlpha2{.name = "alpha2",
                        .type = ParamType::kChannels,
                        .default_value = "0.25",
                        .constraint = Constraint::Range(0.0, 1.0),
                        .doc = "exponent of fal in z3'"};
const ParamSpec kDelta{.name = "delta",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .default_value = "0.01",
                       .constraint = Constraint::Positive(),
                       .doc = "half-width of fal's linear zone"};
const ParamSpec kB0{.name = "b0",
                    .type = ParamType::kChannels,
                    .required = true,
                    .doc = "nominal input gain (1/I)"};

}  // namespace

double Fal(double e, double alpha, double delta) {
  const double magnitude = std::fabs(e);
  if (magnitude <= delta) return e / std::pow(delta, 1.0 - alpha);
  return std::copysign(std::pow(magnitude, alpha), e);
}

Neso::Neso(std::string name, NesoParameters p, int width)
    : Block(std::move(name), "neso"), width_(width) {
  if (width < 1) throw std::invalid_argument("a neso needs width >= 1");
  beta1_ = DeclareParameter(kBeta1, std::move(p.beta1), width);
  beta2_ = DeclareParameter(kBeta2, std::move(p.beta2), width);
  beta3_ = DeclareParameter(kBeta3, std::move(p.beta3), width);
  alpha1_ = DeclareParameter(kAlpha1, std::move(p.alpha1), width);
  alpha2_ = DeclareParameter(kAlpha2, std::move(p.alpha2), width);
  delta_ = DeclareParameter(kDelta, std::move(p.delta), width);
  b0_ = DeclareParameter(kB0, std::move(p.b0), width);
  initial_ = DeclareParameter(kInitial, std::move(p.initial), 3 * width, "3*width");
  DeclareInputPort("y", width);
  DeclareInputPort("u", width);
  DeclareOutputPort("z", 3 * width, /* feedthrough = */ {});
  DeclareContinuousState(3 * width, initial_);
  DeclareSampleTime(SampleTime::Continuous());
}

BlockDescriptor Neso::Describe() {
  BlockDescriptor d;
  d.type = "neso";
  d.summary = "Nonlinear extended state observer (angle, rate, lumped disturbance per channel)";
  d.equations =
      "e = z1 - y,  z1' = z2 - beta1 e,  z2' = z3 - beta2 fal(e, alpha1, delta) + b0 u,  "
      "z3' = -beta3 fal(e, alpha2, delta)\n"
      "fal(e, a, d) = e / d^(1-a) if |e| <= d, else |e|^a sign(e)";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kBeta1,
      kBeta2,
      kBeta3,
      kAlpha1,
      kAlpha2,
      kDelta,
      kB0,
      kInitial,
  };
  d.inputs = {{.name = "y", .width = "width", .doc = "measured output"},
              {.name = "u", .width = "width", .doc = "control applied"}};
  d.outputs = {
      {.name = "z", .width = "3*width", .doc = "[z1, z2, z3] per channel (no feedthrough)"}};
  return d;
}

std::unique_ptr<Block> Neso::Make(const BlockArgs& args) {
  NesoParameters p;
  p.beta1 = args.Channels(kBeta1.name);
  p.beta2 = args.Channels(kBeta2.name);
  p.beta3 = args.Channels(kBeta3.name);
  p.alpha1 = args.Channels(kAlpha1.name);
  p.alpha2 = args.Channels(kAlpha2.name);
  p.delta = args.Channels(kDelta.name);
  p.b0 = args.Channels(kB0.name);
  p.initial = args.Vector(kInitial.name);
  return std::make_unique<Neso>(args.id(), std::move(p), args.width());
}

void Neso::CalcOutput(const BlockContext& c, int, double* z) const {
  std::copy(c.continuous_state(), c.continuous_state() + 3 * width_, z);
}

void Neso::CalcDerivatives(const BlockContext& c, double* zdot) const {
  const double* z = c.continuous_state();
  const double* y = c.input(0);
  const double* u = c.input(1);
  const double *beta1 = c.parameter(beta1_), *beta2 = c.parameter(beta2_),
               *beta3 = c.parameter(beta3_);
  const double *alpha1 = c.parameter(alpha1_), *alpha2 = c.parameter(alpha2_);
  const double *delta = c.parameter(delta_), *b0 = c.parameter(b0_);
  for (int i = 0; i < width_; ++i) {
    const double e = z[3 * i] - y[i];
    zdot[3 * i] = z[3 * i + 1] - beta1[i] * e;
    zdot[3 * i + 1] = z[3 * i + 2] - beta2[i] * Fal(e, alpha1[i], delta[i]) + b0[i] * u[i];
    zdot[3 * i + 2] = -beta3[i] * Fal(e, alpha2[i], delta[i]);
  }
}

}  // namespace blockflow
