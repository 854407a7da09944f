#include "blockflow/blocks/nonlinear/saturation.h"

#include <algorithm>
#include <stdexcept>

namespace blockflow {

namespace {
// `v` broadcast to `width` values; throws unless it has 1 or `width`.
std::vector<double> PerChannel(std::vector<double> v, size_t width, const char* name) {
  if (v.size() == 1) v.assign(width, v[0]);
  if (v.size() != width)
    throw std::invalid_argument(std::string(name) + " must have 1 or " +
                                std::to_string(width) + " values");
  return v;
}
}  // namespace

Saturation::Saturation(std::string name, std::vector<double> lower, std::vector<double> upper,
                       int width)
    : Block(std::move(name), "saturation"), width_(width) {
  lower = PerChannel(std::move(lower), width, "lower");
  upper = PerChannel(std::move(upper), width, "upper");
  for (int i = 0; i < width; ++i)
    if (!(lower[i] <= upper[i]))
      throw std::invalid_argument("lower limit above upper limit in channel " + std::to_string(i));
  lower_ = DeclareParameter("lower", std::move(lower));
  upper_ = DeclareParameter("upper", std::move(upper));
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
}

BlockDescriptor Saturation::Describe() {
  BlockDescriptor d;
  d.type = "saturation";
  d.summary = "Limit a signal to [lower, upper]";
  d.equations = "y = clamp(u, lower, upper)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {
      {"lower", ParamType::kChannels, "any", "-1", false, {}, {}, "lower limit"},
      {"upper", ParamType::kChannels, "any", "1", false, {}, {}, "upper limit (>= lower)"},
  };
  d.inputs = {{"u", "width", false, ""}};
  d.outputs = {{"y", "width", false, "the limited signal"}};
  return d;
}

std::unique_ptr<Block> Saturation::Make(const BlockArgs& args) {
  std::vector<double> lower = args.Channels("lower");
  std::vector<double> upper = args.Channels("upper");
  for (int i = 0; i < args.width(); ++i)
    if (lower[i] > upper[i])
      args.Fail("lower", ErrorKind::kOutOfRange,
                "is above upper in channel " + std::to_string(i));
  return std::make_unique<Saturation>(args.id(), std::move(lower), std::move(upper),
                                      args.width());
}

void Saturation::CalcOutput(const BlockContext& c, int, double* y) const {
  const double* u = c.input(0);
  const double* lower = c.parameter(lower_);
  const double* upper = c.parameter(upper_);
  // Written with min/max rather than std::clamp, so that an override that
  // puts lower above upper is still defined (upper wins).
  for (int i = 0; i < width_; ++i) y[i] = std::min(std::max(u[i], lower[i]), upper[i]);
}

}  // namespace blockflow
