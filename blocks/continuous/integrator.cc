#include "blockflow/blocks/continuous/integrator.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace blockflow {

namespace {

const ParamSpec kInitial{.name = "initial",
                         .type = ParamType::kChannels,
                         .unit = "any",
                         .default_value = "0",
                         .doc = "x(0)"};
const ParamSpec kLower{.name = "lower",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .doc = "lower limit (none by default)"};
const ParamSpec kUpper{.name = "upper",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .doc = "upper limit (none by default)"};

}  // namespace

Integrator::Integrator(std::string name, std::vector<double> initial,
                       std::vector<double> lower, std::vector<double> upper)
    : Block(std::move(name), "integrator"), width_(static_cast<int>(initial.size())) {
  initial = CheckedParameter(kInitial, std::move(initial));
  // No limit is an infinite one, which no rule admits: the limits are
  // declared by name, and checked against each other and initial here.
  if (lower.size() == 1) lower.assign(width_, lower[0]);
  if (upper.size() == 1) upper.assign(width_, upper[0]);
  if (lower.size() != initial.size() || upper.size() != initial.size())
    FailParameter(lower.size() != initial.size() ? kLower : kUpper, ErrorKind::kWidthMismatch,
                  "expected 1 value or one per channel of initial");
  for (int i = 0; i < width_; ++i) {
    if (!(lower[i] <= upper[i]))
      FailParameter(kLower, ErrorKind::kOutOfRange,
                    "is above upper in channel " + std::to_string(i));
    if (!(initial[i] >= lower[i] && initial[i] <= upper[i]))
      FailParameter(kInitial, ErrorKind::kOutOfRange,
                    "lies outside [lower, upper] in channel " + std::to_string(i));
  }
  initial_ = DeclareParameter(kInitial, std::move(initial));
  lower_ = DeclareParameter(kLower.name, std::move(lower));
  upper_ = DeclareParameter(kUpper.name, std::move(upper));
  int u = DeclareInputPort("u", width_);
  (void)u;
  DeclareOutputPort("y", width_, /* feedthrough = */ {});
  DeclareContinuousState(width_, initial_);
  DeclareSampleTime(SampleTime::Continuous());
}

BlockDescriptor Integrator::Describe() {
  BlockDescriptor d;
  d.type = "integrator";
  d.summary = "Continuous integrator, with optional limits";
  d.equations = "x' = u,  y = clamp(x, lower, upper)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {
      kInitial,
      kLower,
      kUpper,
  };
  d.inputs = {{.name = "u", .width = "width", .doc = "the derivative"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "the integral"}};
  return d;
}

std::unique_ptr<Block> Integrator::Make(const BlockArgs& args) {
  const int n = args.width();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lower =
      args.Has(kLower.name) ? args.Channels(kLower.name) : std::vector<double>(n, -inf);
  std::vector<double> upper =
      args.Has(kUpper.name) ? args.Channels(kUpper.name) : std::vector<double>(n, inf);
  return std::make_unique<Integrator>(args.id(), args.Channels(kInitial.name), std::move(lower),
                                      std::move(upper));
}

void Integrator::CalcOutput(const BlockContext& c, int, double* y) const {
  const double* x = c.continuous_state();
  const double* lo = c.parameter(lower_);
  const double* hi = c.parameter(upper_);
  for (int i = 0; i < width_; ++i) y[i] = std::clamp(x[i], lo[i], hi[i]);
}

void Integrator::CalcDerivatives(const BlockContext& c, double* xdot) const {
  const double* x = c.continuous_state();
  const double* u = c.input(0);
  const double* lo = c.parameter(lower_);
  const double* hi = c.parameter(upper_);
  for (int i = 0; i < width_; ++i) {
    const bool held = (x[i] >= hi[i] && u[i] > 0.0) || (x[i] <= lo[i] && u[i] < 0.0);
    xdot[i] = held ? 0.0 : u[i];
  }
}

}  // namespace blockflow
