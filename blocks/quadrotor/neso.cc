#include "blockflow/blocks/quadrotor/neso.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "blockflow/blocks/kernels/neso.h"
#include "blockflow/blocks/quadrotor/shared_params.h"
#include "blockflow/engine/block_code.h"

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
  return kernels::NesoFal(e, alpha, delta);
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
  kernels::NesoEstimate(width_, c.continuous_state(), z);
}

void Neso::CalcDerivatives(const BlockContext& c, double* zdot) const {
  kernels::NesoDerivatives(width_, c.parameter(beta1_), c.parameter(beta2_), c.parameter(beta3_),
                           c.parameter(alpha1_), c.parameter(alpha2_), c.parameter(delta_),
                           c.parameter(b0_), c.input(0), c.input(1), c.continuous_state(), zdot);
}

bool Neso::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/neso.h");
  code.Statement("blockflow::kernels::NesoEstimate(" + BlockCode::Int(width_) + ", " + code.state() + ", " +
                 code.output(0) + ")");
  return true;
}

bool Neso::EmitDerivatives(BlockCode& code) const {
  code.UseKernel("blocks/kernels/neso.h");
  std::string args = BlockCode::Int(width_);
  for (int p : {beta1_, beta2_, beta3_, alpha1_, alpha2_, delta_, b0_}) args += ", " + code.parameter(p);
  code.Statement("blockflow::kernels::NesoDerivatives(" + args + ", " + code.input(0) + ", " + code.input(1) +
                 ", " + code.state() + ", " + code.derivative() + ")");
  return true;
}

}  // namespace blockflow
