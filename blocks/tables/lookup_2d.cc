#include "blockflow/blocks/tables/lookup_2d.h"

#include "blockflow/blocks/kernels/lookup_2d.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kRowBreakpoints{.name = "row_breakpoints",
                                .type = ParamType::kVector,
                                .unit = "any",
                                .required = true,
                                .doc = "u0's breakpoints, one per table row (at least 2, strictly "
                                       "increasing)"};
const ParamSpec kColumnBreakpoints{.name = "column_breakpoints",
                                   .type = ParamType::kVector,
                                   .unit = "any",
                                   .required = true,
                                   .doc = "u1's breakpoints, one per table column (at least 2, "
                                          "strictly increasing)"};
const ParamSpec kTable{.name = "table",
                       .type = ParamType::kMatrix,
                       .unit = "any",
                       .required = true,
                       .doc = "rows = len(row_breakpoints) (u0), columns = len(column_breakpoints) "
                              "(u1): table[i][j] is the value at (row_breakpoints[i], "
                              "column_breakpoints[j])"};

}  // namespace

Lookup2d::Lookup2d(std::string name, std::vector<double> row_breakpoints,
                   std::vector<double> column_breakpoints, std::vector<double> table, int rows,
                   int cols, Interpolation interpolation, Extrapolation extrapolation, int width,
                   bool locate_crossings)
    : Block(std::move(name), "lookup_2d"),
      rows_(CheckedAxis(kRowBreakpoints, std::move(row_breakpoints), interpolation)),
      cols_(CheckedAxis(kColumnBreakpoints, std::move(column_breakpoints), interpolation)),
      flat_(interpolation != Interpolation::kLinear),
      extrapolate_(extrapolation == Extrapolation::kLinear),
      width_(width) {
  if (flat_ && extrapolate_)
    FailParameter(ExtrapolationParam(), ErrorKind::kBadValue,
                  "'linear' needs interpolation: linear (a flat table holds its end values)");
  if (rows != rows_.size() || cols != cols_.size() ||
      table.size() != static_cast<size_t>(rows) * static_cast<size_t>(cols))
    FailParameter(kTable, ErrorKind::kWidthMismatch,
                  "is " + std::to_string(rows) + " x " + std::to_string(cols) + ", expected " +
                      std::to_string(rows_.size()) + " x " + std::to_string(cols_.size()) +
                      " (rows = len(row_breakpoints), columns = len(column_breakpoints))");
  table_ = DeclareParameter(kTable, std::move(table));
  const int u0 = DeclareInputPort("u0", width);
  const int u1 = DeclareInputPort("u1", width);
  DeclareOutputPort("y", width, {u0, u1});
  if (flat_) {
    std::vector<int> directions;
    for (int i = 0; i < width; ++i) directions.insert(directions.end(), {1, -1, 1, -1});
    DeclareZeroCrossings(std::move(directions), 2 * width, locate_crossings);
  }
}

LookupAxis Lookup2d::CheckedAxis(const ParamSpec& spec, std::vector<double> breakpoints,
                                 Interpolation interpolation) const {
  if (std::string problem = BreakpointsProblem(breakpoints, spec.name); !problem.empty())
    FailParameter(spec, ErrorKind::kBadValue, problem);
  return LookupAxis(std::move(breakpoints), interpolation);
}

BlockDescriptor Lookup2d::Describe() {
  BlockDescriptor d;
  d.type = "lookup_2d";
  d.summary = "Two-dimensional lookup table: u0 picks the row, u1 the column, elementwise";
  d.equations =
      "table T: rows = len(row_breakpoints) (u0), columns = len(column_breakpoints) (u1). "
      "linear (bilinear): y = (1-a)(1-b) T[i][j] + a(1-b) T[i+1][j] + (1-a)b T[i][j+1] + ab "
      "T[i+1][j+1], i, a the interval and fraction of u0 on the rows, j, b of u1 on the "
      "columns, clipped to [0, 1] beyond the ends (clip) or not (linear extrapolation). "
      "nearest/below/above: y = T[k][l], k and l the rows' and columns' cells as lookup_1d's "
      "(flat tables clip and declare zero crossings at their steps; linear declares none)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kRowBreakpoints, kColumnBreakpoints, kTable, InterpolationParam(),
              ExtrapolationParam(), ZeroCrossingParam()};
  d.inputs = {{.name = "u0", .width = "width", .doc = "the row input (row_breakpoints)"},
              {.name = "u1", .width = "width", .doc = "the column input (column_breakpoints)"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "the table's value at (u0, u1)"}};
  return d;
}

std::unique_ptr<Block> Lookup2d::Make(const BlockArgs& args) {
  const Eigen::MatrixXd m = args.Matrix(kTable.name);
  std::vector<double> table;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) table.push_back(m(i, j));
  return std::make_unique<Lookup2d>(
      args.id(), args.Vector(kRowBreakpoints.name), args.Vector(kColumnBreakpoints.name),
      std::move(table), static_cast<int>(m.rows()), static_cast<int>(m.cols()),
      InterpolationNamed(args.Choice(InterpolationParam().name)),
      ExtrapolationNamed(args.Choice(ExtrapolationParam().name)), args.width(),
      ZeroCrossingLocated(args));
}

void Lookup2d::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::Lookup2dOutput(width_, rows_.size(), cols_.size(), flat_, extrapolate_, rows_.breakpoints(),
                          cols_.breakpoints(), c.parameter(table_), flat_ ? c.mode() : nullptr, c.input(0),
                          c.input(1), y);
}

bool Lookup2d::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/lookup_2d.h");
  code.Statement("{ static const double rows[] = " + rows_.ArrayInitializer() +
                 "; static const double cols[] = " + cols_.ArrayInitializer() +
                 "; blockflow::kernels::Lookup2dOutput(" + BlockCode::Int(width_) + ", " + BlockCode::Int(rows_.size()) +
                 ", " + BlockCode::Int(cols_.size()) + ", " + BlockCode::Bool(flat_) + ", " +
                 BlockCode::Bool(extrapolate_) + ", rows, cols, " + code.parameter(table_) + ", " +
                 (flat_ ? code.mode() : std::string("nullptr")) + ", " + code.input(0) + ", " + code.input(1) + ", " +
                 code.output(0) + "); }");
  return true;
}

void Lookup2d::CalcZeroCrossings(const BlockContext& c, double* g) const {
  if (!flat_) return;  // no functions
  const double* u0 = c.input(0);
  const double* u1 = c.input(1);
  const double* cell = c.mode();
  for (int i = 0; i < width_; ++i) {
    rows_.CellCrossings(u0[i], static_cast<int>(cell[2 * i]), g + 4 * i);
    cols_.CellCrossings(u1[i], static_cast<int>(cell[2 * i + 1]), g + 4 * i + 2);
  }
}

void Lookup2d::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double*) const {
  if (!flat_) return;  // no modes
  const double* u0 = c.input(0);
  const double* u1 = c.input(1);
  for (int i = 0; i < width_; ++i) {
    double* cell = mode + 2 * i;
    if (!crossed) {
      cell[0] = rows_.Cell(u0[i]);
      cell[1] = cols_.Cell(u1[i]);
      continue;
    }
    const int* x = crossed + 4 * i;
    cell[0] = rows_.CellAfterCrossing(u0[i], static_cast<int>(cell[0]), x[0], x[1]);
    cell[1] = cols_.CellAfterCrossing(u1[i], static_cast<int>(cell[1]), x[2], x[3]);
  }
}

}  // namespace blockflow
