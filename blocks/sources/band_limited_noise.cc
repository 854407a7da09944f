#include "blockflow/blocks/sources/band_limited_noise.h"

#include <cmath>

namespace blockflow {

namespace {

const ParamSpec kPower{.name = "power",
                       .type = ParamType::kChannels,
                       .default_value = "1",
                       .constraint = Constraint::NonNegative(),
                       .doc = "noise power (the height of the power spectral density)"};

}  // namespace

BandLimitedNoise::BandLimitedNoise(std::string name, std::vector<double> power, double seed,
                                   double period)
    : RandomSource(std::move(name), "band_limited_noise", static_cast<int>(power.size()), seed,
                   period) {
  power_ = DeclareParameter(kPower, std::move(power), width());
}

BlockDescriptor BandLimitedNoise::Describe() {
  BlockDescriptor d;
  d.type = "band_limited_noise";
  d.summary = "Band-limited white noise on the portable random stream";
  d.equations = "y = sqrt(power / Tn) z, z ~ N(0, 1) drawn per channel at each hit";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kPower,
      SeedParam(),
      SampleTimeParam("0.02", "Tn, the period of the draws, in s"),
  };
  d.outputs = {{.name = "y", .width = "width", .doc = "the noise"}};
  return d;
}

std::unique_ptr<Block> BandLimitedNoise::Make(const BlockArgs& args) {
  return std::make_unique<BandLimitedNoise>(args.id(), args.Channels(kPower.name),
                                            args.Real(SeedParam().name), CheckedPeriod(args));
}

void BandLimitedNoise::CalcOutput(const BlockContext& c, int, double* y) const {
  const double* power = c.parameter(power_);
  const double* z = c.discrete_state();
  for (int i = 0; i < width(); ++i) y[i] = std::sqrt(power[i] / period()) * z[i];
}

}  // namespace blockflow
