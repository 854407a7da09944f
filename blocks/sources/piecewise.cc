#include "blockflow/blocks/sources/piecewise.h"

#include <stdexcept>

#include "blockflow/blocks/kernels/piecewise.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kPoints{.name = "points",
                        .type = ParamType::kTable,
                        .unit = "any",
                        .required = true,
                        .doc = "rows [t, value] or [t, v0, v1, ...], times increasing"};

}  // namespace

Piecewise::Piecewise(std::string name, std::vector<double> times, std::vector<double> values,
                     int width, SampleTime sample_time)
    : Block(std::move(name), "piecewise"), width_(width), rows_(static_cast<int>(times.size())) {
  if (rows_ == 0 || values.size() != times.size() * static_cast<size_t>(width))
    FailParameter(kPoints, ErrorKind::kWidthMismatch, "needs one row of width values per time");
  for (int k = 1; k < rows_; ++k)
    if (!(times[k] > times[k - 1]))
      FailParameter(kPoints, ErrorKind::kBadValue, "times must increase from row to row");
  // One parameter, rows [t, v0, ..., v_{width-1}], as the diagram writes it.
  std::vector<double> points;
  for (int k = 0; k < rows_; ++k) {
    points.push_back(times[k]);
    points.insert(points.end(), values.begin() + k * width, values.begin() + (k + 1) * width);
  }
  points_ = DeclareParameter(kPoints, std::move(points));
  DeclareOutputPort("y", width_, {});
  DeclareOutputPort("ydot", width_, {});
  DeclareOutputPort("yddot", width_, {});
  DeclareSampleTime(sample_time);
  DeclareTimeVarying();
}

BlockDescriptor Piecewise::Describe() {
  BlockDescriptor d;
  d.type = "piecewise";
  d.summary = "Piecewise-constant reference, with its (zero) derivatives";
  d.equations = "y = value of the last row [t, value] with t reached;  ydot = yddot = 0";
  d.width_rule = WidthRule::kNone;
  d.params = {
      kPoints,
      {.name = "width",
       .type = ParamType::kInt,
       .constraint = Constraint::Range(1, kMaxPortWidth),
       .doc = "number of channels (default: the values per row)"},
      SampleTimeParam("continuous"),
  };
  d.outputs = {{.name = "y", .width = "width", .doc = "the level"},
               {.name = "ydot", .width = "width", .doc = "its derivative (0)"},
               {.name = "yddot", .width = "width", .doc = "its second derivative (0)"}};
  return d;
}

std::unique_ptr<Block> Piecewise::Make(const BlockArgs& args) {
  const ParamValue& p = args.Get(kPoints.name);
  if (p.shape != ParamValue::Shape::kMatrix || p.cols < 2)
    args.Fail(kPoints.name, ErrorKind::kBadValue,
              "expected rows [t, value], e.g. [[0, 0], [2, 1]]");
  const int per_row = p.cols - 1;
  const int width = args.Has("width") ? args.Int("width") : per_row;
  if (per_row != 1 && per_row != width)
    args.Fail(kPoints.name, ErrorKind::kWidthMismatch,
              "rows have " + std::to_string(per_row) + " values, expected 1 or width = " +
                  std::to_string(width));
  std::vector<double> times, values;
  for (const std::vector<double>& row : args.Table(kPoints.name)) {
    if (!times.empty() && !(row[0] > times.back()))
      args.Fail(kPoints.name, ErrorKind::kBadValue, "times must increase from row to row");
    times.push_back(row[0]);
    for (int i = 0; i < width; ++i) values.push_back(row[per_row == 1 ? 1 : 1 + i]);
  }
  return std::make_unique<Piecewise>(args.id(), std::move(times), std::move(values), width,
                                     args.sample_time());
}

void Piecewise::CalcOutput(const BlockContext& c, int port, double* y) const {
  kernels::PiecewiseOutput(port, width_, rows_, c.time(), c.parameter(points_), y);
}

bool Piecewise::EmitOutput(BlockCode& code, int port) const {
  code.UseKernel("blocks/kernels/piecewise.h");
  code.Statement("blockflow::kernels::PiecewiseOutput(" + BlockCode::Int(port) + ", " + BlockCode::Int(width_) +
                 ", " + BlockCode::Int(rows_) + ", " + BlockCode::time() + ", " + code.parameter(points_) + ", " +
                 code.output(port) + ")");
  return true;
}

}  // namespace blockflow
