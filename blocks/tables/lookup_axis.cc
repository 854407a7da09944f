#include "blockflow/blocks/tables/lookup_axis.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "blockflow/blocks/nonlinear/quantizer.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

std::string Number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

const ParamSpec& InterpolationParam() {
  static const ParamSpec spec{
      .name = "interpolation",
      .type = ParamType::kChoice,
      .default_value = "linear",
      .choices = {"linear", "nearest", "below", "above"},
      .doc = "linear between breakpoints; or flat: the value at the nearest breakpoint (ties: "
             "the upper), the one below (bp <= u) or the one above (u <= bp)"};
  return spec;
}

const ParamSpec& ExtrapolationParam() {
  static const ParamSpec spec{
      .name = "extrapolation",
      .type = ParamType::kChoice,
      .default_value = "clip",
      .choices = {"clip", "linear"},
      .doc = "beyond the end breakpoints: clip (the end value) or linear (the end interval's "
             "line; needs interpolation: linear)"};
  return spec;
}

Interpolation InterpolationNamed(const std::string& name) {
  if (name == "linear") return Interpolation::kLinear;
  if (name == "nearest") return Interpolation::kNearest;
  if (name == "below") return Interpolation::kBelow;
  if (name == "above") return Interpolation::kAbove;
  throw std::invalid_argument("unknown interpolation '" + name + "'");
}

Extrapolation ExtrapolationNamed(const std::string& name) {
  if (name == "clip") return Extrapolation::kClip;
  if (name == "linear") return Extrapolation::kLinear;
  throw std::invalid_argument("unknown extrapolation '" + name + "'");
}

std::string BreakpointsProblem(const std::vector<double>& breakpoints, const std::string& name) {
  if (breakpoints.size() < 2)
    return "needs at least 2 breakpoints, got " + std::to_string(breakpoints.size());
  for (size_t k = 0; k < breakpoints.size(); ++k)
    if (!std::isfinite(breakpoints[k]))
      return name + "[" + std::to_string(k) + "] must be a finite number, got " +
             Number(breakpoints[k]);
  for (size_t k = 1; k < breakpoints.size(); ++k)
    if (!(breakpoints[k] > breakpoints[k - 1]))
      return "must increase strictly: " + name + "[" + std::to_string(k) + "] = " +
             Number(breakpoints[k]) + " is not above " + name + "[" + std::to_string(k - 1) +
             "] = " + Number(breakpoints[k - 1]);
  return "";
}

LookupAxis::LookupAxis(std::vector<double> breakpoints, Interpolation interpolation)
    : breakpoints_(std::move(breakpoints)), ties_go_down_(interpolation == Interpolation::kAbove) {
  if (!BreakpointsProblem(breakpoints_, "breakpoints").empty())
    throw std::logic_error("LookupAxis: breakpoints not checked");
  for (size_t j = 0; j + 1 < breakpoints_.size(); ++j) {
    switch (interpolation) {
      case Interpolation::kNearest:
        edges_.push_back(0.5 * (breakpoints_[j] + breakpoints_[j + 1]));
        break;
      case Interpolation::kBelow:
        edges_.push_back(breakpoints_[j + 1]);
        break;
      case Interpolation::kAbove:
      case Interpolation::kLinear:  // unused
        edges_.push_back(breakpoints_[j]);
        break;
    }
  }
}

std::string LookupAxis::ArrayInitializer() const {
  std::string out = "{";
  for (size_t k = 0; k < breakpoints_.size(); ++k) out += (k ? ", " : "") + BlockCode::Real(breakpoints_[k]);
  return out + "}";
}

int LookupAxis::Cell(double u) const {
  // The number of edges below u (and on it, unless ties go down).
  const auto end = ties_go_down_ ? std::lower_bound(edges_.begin(), edges_.end(), u)
                                 : std::upper_bound(edges_.begin(), edges_.end(), u);
  return static_cast<int>(end - edges_.begin());
}

void LookupAxis::CellCrossings(double u, int cell, double* g) const {
  const int last = size() - 1;
  g[0] = cell < last ? u - edges_[cell] : -1.0;
  g[1] = cell > 0 ? u - edges_[cell - 1] : 1.0;
}

int LookupAxis::CellAfterCrossing(double u, int cell, int up_crossed, int down_crossed) const {
  const double next = LevelAfterCrossing(cell, Cell(u), up_crossed, down_crossed);
  return std::clamp(static_cast<int>(next), 0, size() - 1);
}

}  // namespace blockflow
