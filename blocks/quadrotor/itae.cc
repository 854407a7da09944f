#include "blockflow/blocks/quadrotor/itae.h"

#include <cmath>

namespace blockflow {

Itae::Itae(std::string name, int width, double w1, double w2)
    : Block(std::move(name), "itae"), width_(width) {
  w1_ = DeclareParameter("w1", {w1});
  w2_ = DeclareParameter("w2", {w2});
  DeclareInputPort("e", width);
  DeclareInputPort("u", width, /* optional = */ true);
  DeclareOutputPort("J", 1, {});
  DeclareOutputPort("per_channel", width, {});
  // States: integral(t |e_i|) for every channel, then integral(u_i^2).
  DeclareContinuousState(2 * width);
  DeclareSampleTime(SampleTime::Continuous());
}

BlockDescriptor Itae::Describe() {
  BlockDescriptor d;
  d.type = "itae";
  d.summary = "The paper's cost (eq. 29): w1 * ITAE + w2 * control energy";
  d.equations = "J = sum_i w1 * integral(t |e_i|) + w2 * integral(u_i^2)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {
      {"w1", ParamType::kReal, "", "1", false, Constraint::NonNegative(), {}, "weight of ITAE"},
      {"w2", ParamType::kReal, "", "0", false, Constraint::NonNegative(), {},
       "weight of integral(u^2)"},
  };
  d.inputs = {{"e", "width", false, "the tracking error"},
              {"u", "width", true, "the control"}};
  d.outputs = {{"J", "1", false, "the cost"},
               {"per_channel", "width", false, "each channel's share of J"}};
  return d;
}

std::unique_ptr<Block> Itae::Make(const BlockArgs& args) {
  return std::make_unique<Itae>(args.id(), args.width(), args.Real("w1"), args.Real("w2"));
}

void Itae::CalcOutput(const BlockContext& c, int port, double* y) const {
  const double* x = c.continuous_state();
  const double w1 = c.scalar_parameter(w1_), w2 = c.scalar_parameter(w2_);
  double total = 0.0;
  for (int i = 0; i < width_; ++i) {
    const double share = w1 * x[i] + w2 * x[width_ + i];
    if (port == 1) y[i] = share;
    total += share;
  }
  if (port == 0) y[0] = total;
}

void Itae::CalcDerivatives(const BlockContext& c, double* xdot) const {
  const double* e = c.input(0);
  const double* u = c.input(1);
  const double t = c.time();
  for (int i = 0; i < width_; ++i) {
    xdot[i] = t * std::fabs(e[i]);
    xdot[width_ + i] = u[i] * u[i];
  }
}

}  // namespace blockflow
