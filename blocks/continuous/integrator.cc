#include "blockflow/blocks/continuous/integrator.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace blockflow {

Integrator::Integrator(std::string name, std::vector<double> initial,
                       std::vector<double> lower, std::vector<double> upper)
    : Block(std::move(name), "integrator"), width_(static_cast<int>(initial.size())) {
  for (int i = 0; i < width_; ++i)
    if (!(lower[i] <= upper[i]))
      throw std::invalid_argument("lower limit above upper limit in channel " + std::to_string(i));
  initial_ = DeclareParameter("initial", std::move(initial));
  lower_ = DeclareParameter("lower", std::move(lower));
  upper_ = DeclareParameter("upper", std::move(upper));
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
      {"initial", ParamType::kChannels, "any", "0", false, {}, {}, "x(0)"},
      {"lower", ParamType::kChannels, "any", "", false, {}, {}, "lower limit (none by default)"},
      {"upper", ParamType::kChannels, "any", "", false, {}, {}, "upper limit (none by default)"},
  };
  d.inputs = {{"u", "width", false, "the derivative"}};
  d.outputs = {{"y", "width", false, "the integral"}};
  return d;
}

std::unique_ptr<Block> Integrator::Make(const BlockArgs& args) {
  const int n = args.width();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lower = args.Has("lower") ? args.Channels("lower") : std::vector<double>(n, -inf);
  std::vector<double> upper = args.Has("upper") ? args.Channels("upper") : std::vector<double>(n, inf);
  std::vector<double> initial = args.Channels("initial");
  for (int i = 0; i < n; ++i) {
    if (lower[i] > upper[i]) args.Fail("lower", ErrorKind::kOutOfRange, "is above upper");
    if (initial[i] < lower[i] || initial[i] > upper[i])
      args.Fail("initial", ErrorKind::kOutOfRange, "lies outside [lower, upper]");
  }
  return std::make_unique<Integrator>(args.id(), std::move(initial), std::move(lower),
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
