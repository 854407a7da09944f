#include "blockflow/blocks/quadrotor/shaping_filter.h"

#include <algorithm>

namespace blockflow {

ShapingFilter::ShapingFilter(std::string name, std::vector<double> tau_s,
                             std::vector<double> rho, std::vector<double> d0)
    : Block(std::move(name), "shaping_filter"), width_(static_cast<int>(tau_s.size())) {
  tau_s_ = DeclareParameter("tau_s", std::move(tau_s));
  rho_ = DeclareParameter("rho", std::move(rho));
  d0_ = DeclareParameter("d0", std::move(d0));
  DeclareInputPort("q", width_);
  DeclareOutputPort("d", width_, {});
  DeclareContinuousState(width_, d0_);
  DeclareSampleTime(SampleTime::Continuous());
}

BlockDescriptor ShapingFilter::Describe() {
  BlockDescriptor d;
  d.type = "shaping_filter";
  d.summary = "Gauss-Markov wind-gust shaping filter (paper eq. 2)";
  d.equations = "d' = -d / tau_s + rho q";
  d.width_rule = WidthRule::kFromInput;
  d.params = {
      {"tau_s", ParamType::kChannels, "s", "3.2", false, Constraint::Positive(), {}, "time constant"},
      {"rho", ParamType::kChannels, "", "0.5", false, {}, {}, "gain on the white noise"},
      {"d0", ParamType::kChannels, "any", "0", false, {}, {}, "d(0)"},
  };
  d.inputs = {{"q", "width", false, "white noise"}};
  d.outputs = {{"d", "width", false, "the gust, as an angular acceleration (rad/s^2)"}};
  return d;
}

std::unique_ptr<Block> ShapingFilter::Make(const BlockArgs& args) {
  return std::make_unique<ShapingFilter>(args.id(), args.Channels("tau_s"), args.Channels("rho"),
                                         args.Channels("d0"));
}

void ShapingFilter::CalcOutput(const BlockContext& c, int, double* y) const {
  std::copy(c.continuous_state(), c.continuous_state() + width_, y);
}

void ShapingFilter::CalcDerivatives(const BlockContext& c, double* xdot) const {
  const double* d = c.continuous_state();
  const double* q = c.input(0);
  const double* tau_s = c.parameter(tau_s_);
  const double* rho = c.parameter(rho_);
  for (int i = 0; i < width_; ++i) xdot[i] = -d[i] / tau_s[i] + rho[i] * q[i];
}

}  // namespace blockflow
