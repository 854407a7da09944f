#include "blockflow/blocks/quadrotor/itae.h"

#include <cmath>

#include "blockflow/blocks/kernels/itae.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kW1{.name = "w1",
                    .type = ParamType::kReal,
                    .default_value = "1",
                    .constraint = Constraint::NonNegative(),
                    .doc = "weight of ITAE"};
const ParamSpec kW2{.name = "w2",
                    .type = ParamType::kReal,
                    .default_value = "0",
                    .constraint = Constraint::NonNegative(),
                    .doc = "weight of integral(u^2)"};

}  // namespace

Itae::Itae(std::string name, int width, double w1, double w2)
    : Block(std::move(name), "itae"), width_(width) {
  w1_ = DeclareParameter(kW1, w1);
  w2_ = DeclareParameter(kW2, w2);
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
      kW1,
      kW2,
  };
  d.inputs = {{.name = "e", .width = "width", .doc = "the tracking error"},
              {.name = "u", .width = "width", .optional = true, .doc = "the control"}};
  d.outputs = {{.name = "J", .width = "1", .doc = "the cost"},
               {.name = "per_channel", .width = "width", .doc = "each channel's share of J"}};
  return d;
}

std::unique_ptr<Block> Itae::Make(const BlockArgs& args) {
  return std::make_unique<Itae>(args.id(), args.width(), args.Real(kW1.name), args.Real(kW2.name));
}

void Itae::CalcOutput(const BlockContext& c, int port, double* y) const {
  kernels::ItaeOutput(port, width_, c.parameter(w1_), c.parameter(w2_), c.continuous_state(), y);
}

void Itae::CalcDerivatives(const BlockContext& c, double* xdot) const {
  kernels::ItaeDerivatives(width_, c.time(), c.input(0), c.input(1), xdot);
}

bool Itae::EmitOutput(BlockCode& code, int port) const {
  code.UseKernel("blocks/kernels/itae.h");
  code.Statement("blockflow::kernels::ItaeOutput(" + BlockCode::Int(port) + ", " + BlockCode::Int(width_) + ", " +
                 code.parameter(w1_) + ", " + code.parameter(w2_) + ", " + code.state() + ", " +
                 code.output(port) + ")");
  return true;
}

bool Itae::EmitDerivatives(BlockCode& code) const {
  code.UseKernel("blocks/kernels/itae.h");
  code.Statement("blockflow::kernels::ItaeDerivatives(" + BlockCode::Int(width_) + ", " + BlockCode::time() +
                 ", " + code.input(0) + ", " + code.input(1) + ", " + code.derivative() + ")");
  return true;
}

}  // namespace blockflow
