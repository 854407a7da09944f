#include "blockflow/blocks/nonlinear/coulomb_viscous_friction.h"

#include <algorithm>

#include "blockflow/blocks/kernels/coulomb_viscous_friction.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {
const ParamSpec kOffset{.name = "offset",
                        .type = ParamType::kChannels,
                        .unit = "any",
                        .default_value = "1",
                        .constraint = Constraint::NonNegative(),
                        .doc = "Coulomb friction: the jump of y at u = 0 is 2 offset (>= 0)"};
const ParamSpec kGain{.name = "gain",
                      .type = ParamType::kChannels,
                      .unit = "any",
                      .default_value = "1",
                      .constraint = Constraint::NonNegative(),
                      .doc = "viscous friction coefficient (>= 0)"};
}  // namespace

CoulombViscousFriction::CoulombViscousFriction(std::string name, std::vector<double> offset,
                                               std::vector<double> gain, int width,
                                               bool locate_crossings)
    : Block(std::move(name), "coulomb_viscous_friction"), width_(width) {
  offset_ = DeclareParameter(kOffset, std::move(offset), width);
  gain_ = DeclareParameter(kGain, std::move(gain), width);
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
  DeclareZeroCrossings(std::vector<int>(width, 0), width, locate_crossings);
}

BlockDescriptor CoulombViscousFriction::Describe() {
  BlockDescriptor d;
  d.type = "coulomb_viscous_friction";
  d.summary = "Coulomb and viscous friction: a jump at zero plus a gain";
  d.equations = "y = sign(u) (gain |u| + offset) = gain u + offset sign(u);  y = 0 at u = 0";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kOffset, kGain, ZeroCrossingParam()};
  d.inputs = {{.name = "u", .width = "width", .doc = "the velocity"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "the friction"}};
  return d;
}

std::unique_ptr<Block> CoulombViscousFriction::Make(const BlockArgs& args) {
  return std::make_unique<CoulombViscousFriction>(args.id(), args.Channels(kOffset.name),
                                                  args.Channels(kGain.name), args.width(),
                                                  ZeroCrossingLocated(args));
}

void CoulombViscousFriction::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::CoulombViscousFrictionOutput(width_, c.parameter(offset_), c.parameter(gain_), c.mode(), c.input(0), y);
}

bool CoulombViscousFriction::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/coulomb_viscous_friction.h");
  code.Statement("blockflow::kernels::CoulombViscousFrictionOutput(" + BlockCode::Int(width_) + ", " +
                 code.parameter(offset_) + ", " + code.parameter(gain_) + ", " + code.mode() + ", " + code.input(0) +
                 ", " + code.output(0) + ")");
  return true;
}

void CoulombViscousFriction::CalcZeroCrossings(const BlockContext& c, double* g) const {
  std::copy(c.input(0), c.input(0) + width_, g);
}

void CoulombViscousFriction::UpdateModes(const BlockContext& c, const int* crossed, double* mode,
                                         double*) const {
  const double* u = c.input(0);
  for (int i = 0; i < width_; ++i) {
    if (!crossed) mode[i] = u[i] > 0.0 ? 1.0 : u[i] < 0.0 ? -1.0 : 0.0;
    else if (crossed[i] != 0) mode[i] = crossed[i];
  }
}

}  // namespace blockflow
