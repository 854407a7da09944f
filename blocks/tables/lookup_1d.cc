#include "blockflow/blocks/tables/lookup_1d.h"

#include "blockflow/blocks/kernels/lookup_1d.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kBreakpoints{.name = "breakpoints",
                             .type = ParamType::kVector,
                             .unit = "any",
                             .required = true,
                             .doc = "the input values bp[0] < bp[1] < ... (at least 2, strictly "
                                    "increasing)"};
const ParamSpec kTable{.name = "table",
                       .type = ParamType::kVector,
                       .unit = "any",
                       .required = true,
                       .doc = "the output value at each breakpoint (one per breakpoint)"};

}  // namespace

Lookup1d::Lookup1d(std::string name, std::vector<double> breakpoints, std::vector<double> table,
                   Interpolation interpolation, Extrapolation extrapolation, int width,
                   bool locate_crossings)
    : Block(std::move(name), "lookup_1d"),
      axis_(CheckedAxis(std::move(breakpoints), interpolation)),
      flat_(interpolation != Interpolation::kLinear),
      extrapolate_(extrapolation == Extrapolation::kLinear),
      width_(width) {
  if (flat_ && extrapolate_)
    FailParameter(ExtrapolationParam(), ErrorKind::kBadValue,
                  "'linear' needs interpolation: linear (a flat table holds its end values)");
  if (table.size() != static_cast<size_t>(axis_.size()))
    FailParameter(kTable, ErrorKind::kWidthMismatch,
                  "has " + std::to_string(table.size()) + " values, expected one per breakpoint (" +
                      std::to_string(axis_.size()) + ")");
  table_ = DeclareParameter(kTable, std::move(table));
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
  if (flat_) {
    std::vector<int> directions;
    for (int i = 0; i < width; ++i) directions.insert(directions.end(), {1, -1});
    DeclareZeroCrossings(std::move(directions), width, locate_crossings);
  }
}

LookupAxis Lookup1d::CheckedAxis(std::vector<double> breakpoints, Interpolation interpolation) const {
  if (std::string problem = BreakpointsProblem(breakpoints, kBreakpoints.name); !problem.empty())
    FailParameter(kBreakpoints, ErrorKind::kBadValue, problem);
  return LookupAxis(std::move(breakpoints), interpolation);
}

BlockDescriptor Lookup1d::Describe() {
  BlockDescriptor d;
  d.type = "lookup_1d";
  d.summary = "One-dimensional lookup table over breakpoints, elementwise";
  d.equations =
      "linear: y = T[i] + a (T[i+1] - T[i]), a = (u - bp[i]) / (bp[i+1] - bp[i]) for bp[i] <= u "
      "< bp[i+1]; beyond the ends a is clipped to [0, 1] (clip) or not (linear extrapolation). "
      "nearest: y = T[k] of the nearest bp[k] (halfway: the upper); below: of the last bp[k] <= "
      "u; above: of the first bp[k] >= u (flat tables clip at the ends and declare zero "
      "crossings at their steps; linear declares none)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kBreakpoints, kTable, InterpolationParam(), ExtrapolationParam(),
              ZeroCrossingParam()};
  d.inputs = {{.name = "u", .width = "width"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "the table's value at u"}};
  return d;
}

std::unique_ptr<Block> Lookup1d::Make(const BlockArgs& args) {
  return std::make_unique<Lookup1d>(
      args.id(), args.Vector(kBreakpoints.name), args.Vector(kTable.name),
      InterpolationNamed(args.Choice(InterpolationParam().name)),
      ExtrapolationNamed(args.Choice(ExtrapolationParam().name)), args.width(),
      ZeroCrossingLocated(args));
}

void Lookup1d::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::Lookup1dOutput(width_, axis_.size(), flat_, extrapolate_, axis_.breakpoints(), c.parameter(table_),
                          flat_ ? c.mode() : nullptr, c.input(0), y);
}

bool Lookup1d::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/lookup_1d.h");
  code.Statement("{ static const double bp[] = " + axis_.ArrayInitializer() +
                 "; blockflow::kernels::Lookup1dOutput(" + BlockCode::Int(width_) + ", " + BlockCode::Int(axis_.size()) +
                 ", " + BlockCode::Bool(flat_) + ", " + BlockCode::Bool(extrapolate_) + ", bp, " +
                 code.parameter(table_) + ", " + (flat_ ? code.mode() : std::string("nullptr")) + ", " +
                 code.input(0) + ", " + code.output(0) + "); }");
  return true;
}

void Lookup1d::CalcZeroCrossings(const BlockContext& c, double* g) const {
  if (!flat_) return;  // no functions
  const double* u = c.input(0);
  const double* cell = c.mode();
  for (int i = 0; i < width_; ++i) axis_.CellCrossings(u[i], static_cast<int>(cell[i]), g + 2 * i);
}

void Lookup1d::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  if (!flat_) return;  // no modes
  const double* u = c.input(0);
  for (int i = 0; i < width_; ++i) {
    const int cell = static_cast<int>(mode[i]);
    mode[i] = crossed ? axis_.CellAfterCrossing(u[i], cell, crossed[2 * i], crossed[2 * i + 1])
                      : axis_.Cell(u[i]);
  }
}

}  // namespace blockflow
