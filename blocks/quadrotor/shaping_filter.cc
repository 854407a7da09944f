#include "blockflow/blocks/quadrotor/shaping_filter.h"

#include <algorithm>

#include "blockflow/blocks/kernels/shaping_filter.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kTauS{.name = "tau_s",
                      .type = ParamType::kChannels,
                      .unit = "s",
                      .default_value = "3.2",
                      .constraint = Constraint::Positive(),
                      .doc = "time constant"};
const ParamSpec kRho{.name = "rho",
                     .type = ParamType::kChannels,
                     .default_value = "0.5",
                     .doc = "gain on the white noise"};
const ParamSpec kD0{.name = "d0",
                    .type = ParamType::kChannels,
                    .unit = "any",
                    .default_value = "0",
                    .doc = "d(0)"};

}  // namespace

ShapingFilter::ShapingFilter(std::string name, std::vector<double> tau_s,
                             std::vector<double> rho, std::vector<double> d0)
    : Block(std::move(name), "shaping_filter"),
      width_(static_cast<int>(std::max({tau_s.size(), rho.size(), d0.size()}))) {
  tau_s_ = DeclareParameter(kTauS, std::move(tau_s), width_);
  rho_ = DeclareParameter(kRho, std::move(rho), width_);
  d0_ = DeclareParameter(kD0, std::move(d0), width_);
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
      kTauS,
      kRho,
      kD0,
  };
  d.inputs = {{.name = "q", .width = "width", .doc = "white noise"}};
  d.outputs = {{.name = "d",
                .width = "width",
                .doc = "the gust, as an angular acceleration (rad/s^2)"}};
  return d;
}

std::unique_ptr<Block> ShapingFilter::Make(const BlockArgs& args) {
  return std::make_unique<ShapingFilter>(args.id(), args.Channels(kTauS.name),
                                         args.Channels(kRho.name), args.Channels(kD0.name));
}

void ShapingFilter::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::ShapingFilterOutput(width_, c.continuous_state(), y);
}

void ShapingFilter::CalcDerivatives(const BlockContext& c, double* xdot) const {
  kernels::ShapingFilterDerivatives(width_, c.parameter(tau_s_), c.parameter(rho_), c.input(0),
                                    c.continuous_state(), xdot);
}

bool ShapingFilter::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/shaping_filter.h");
  code.Statement("blockflow::kernels::ShapingFilterOutput(" + BlockCode::Int(width_) + ", " + code.state() +
                 ", " + code.output(0) + ")");
  return true;
}

bool ShapingFilter::EmitDerivatives(BlockCode& code) const {
  code.UseKernel("blocks/kernels/shaping_filter.h");
  code.Statement("blockflow::kernels::ShapingFilterDerivatives(" + BlockCode::Int(width_) + ", " +
                 code.parameter(tau_s_) + ", " + code.parameter(rho_) + ", " + code.input(0) + ", " +
                 code.state() + ", " + code.derivative() + ")");
  return true;
}

}  // namespace blockflow
