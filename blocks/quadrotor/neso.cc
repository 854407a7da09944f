#include "blockflow/blocks/quadrotor/neso.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace blockflow {

double Fal(double e, double alpha, double delta) {
  const double magnitude = std::fabs(e);
  if (magnitude <= delta) return e / std::pow(delta, 1.0 - alpha);
  return std::copysign(std::pow(magnitude, alpha), e);
}

namespace {
// `v` broadcast to `n` values, each checked; throws unless it has 1 or `n`.
std::vector<double> Checked(std::vector<double> v, size_t n, const char* name,
                            const Constraint& constraint) {
  if (v.size() == 1) v.assign(n, v[0]);
  if (v.size() != n)
    throw std::invalid_argument(std::string(name) + " must have 1 or " + std::to_string(n) +
                                " values");
  for (double x : v)
    if (!std::isfinite(x) || !constraint.Admits(x))
      throw std::invalid_argument(std::string(name) + " must be finite and " +
                                  constraint.ToString());
  return v;
}
}  // namespace

Neso::Neso(std::string name, NesoParameters p, int width)
    : Block(std::move(name), "neso"), width_(width) {
  if (width < 1) throw std::invalid_argument("a neso needs width >= 1");
  const Constraint positive = Constraint::Positive(), unit = Constraint::Range(0.0, 1.0);
  beta1_ = DeclareParameter("beta1", Checked(std::move(p.beta1), width, "beta1", positive));
  beta2_ = DeclareParameter("beta2", Checked(std::move(p.beta2), width, "beta2", positive));
  beta3_ = DeclareParameter("beta3", Checked(std::move(p.beta3), width, "beta3", positive));
  alpha1_ = DeclareParameter("alpha1", Checked(std::move(p.alpha1), width, "alpha1", unit));
  alpha2_ = DeclareParameter("alpha2", Checked(std::move(p.alpha2), width, "alpha2", unit));
  delta_ = DeclareParameter("delta", Checked(std::move(p.delta), width, "delta", positive));
  b0_ = DeclareParameter("b0", Checked(std::move(p.b0), width, "b0", Constraint::None()));
  initial_ = DeclareParameter(
      "initial", Checked(std::move(p.initial), 3 * width, "initial", Constraint::None()));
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
  const Constraint positive = Constraint::Positive(), unit = Constraint::Range(0.0, 1.0);
  d.params = {
      {"beta1", ParamType::kChannels, "", "", true, positive, {}, "gain on e in z1'"},
      {"beta2", ParamType::kChannels, "", "", true, positive, {}, "gain on fal(e, alpha1) in z2'"},
      {"beta3", ParamType::kChannels, "", "", true, positive, {}, "gain on fal(e, alpha2) in z3'"},
      {"alpha1", ParamType::kChannels, "", "0.5", false, unit, {}, "exponent of fal in z2'"},
      {"alpha2", ParamType::kChannels, "", "0.25", false, unit, {}, "exponent of fal in z3'"},
      {"delta", ParamType::kChannels, "any", "0.01", false, positive, {},
       "half-width of fal's linear zone"},
      {"b0", ParamType::kChannels, "", "", true, {}, {}, "nominal input gain (1/I)"},
      {"initial", ParamType::kVector, "any", "0", false, {}, {},
       "initial z: 3*width values (z1, z2, z3 of each channel) or one for all"},
  };
  d.inputs = {{"y", "width", false, "measured output"}, {"u", "width", false, "control applied"}};
  d.outputs = {{"z", "3*width", false, "[z1, z2, z3] per channel (no feedthrough)"}};
  return d;
}

std::unique_ptr<Block> Neso::Make(const BlockArgs& args) {
  const int n = args.width();
  NesoParameters p;
  p.beta1 = args.Channels("beta1");
  p.beta2 = args.Channels("beta2");
  p.beta3 = args.Channels("beta3");
  p.alpha1 = args.Channels("alpha1");
  p.alpha2 = args.Channels("alpha2");
  p.delta = args.Channels("delta");
  p.b0 = args.Channels("b0");
  p.initial = args.Vector("initial");
  if (p.initial.size() != 1 && p.initial.size() != static_cast<size_t>(3 * n))
    args.Fail("initial", ErrorKind::kWidthMismatch,
              "has " + std::to_string(p.initial.size()) + " values, expected 1 or 3*width = " +
                  std::to_string(3 * n));
  return std::make_unique<Neso>(args.id(), std::move(p), n);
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
