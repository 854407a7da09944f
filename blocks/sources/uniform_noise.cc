#include "blockflow/blocks/sources/uniform_noise.h"

namespace blockflow {

namespace {

const ParamSpec kAmplitude{.name = "amplitude",
                           .type = ParamType::kChannels,
                           .unit = "any",
                           .default_value = "1",
                           .constraint = Constraint::NonNegative(),
                           .doc = "dM: the noise lies in [-dM, dM]"};

}  // namespace

UniformNoise::UniformNoise(std::string name, std::vector<double> amplitude, double seed,
                           double period)
    : RandomSource(std::move(name), "uniform_noise", static_cast<int>(amplitude.size()), seed,
                   period) {
  amplitude_ = DeclareParameter(kAmplitude, std::move(amplitude), width());
}

BlockDescriptor UniformNoise::Describe() {
  BlockDescriptor d;
  d.type = "uniform_noise";
  d.summary = "Uniform random disturbance in [-amplitude, amplitude], held between hits";
  d.equations = "y = amplitude (2 u - 1), u ~ U[0, 1) drawn per channel at each hit";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kAmplitude,
      SeedParam(),
      SampleTimeParam("0.02", "the period of the draws, in s"),
  };
  d.outputs = {{.name = "y", .width = "width", .doc = "the noise"}};
  return d;
}

std::unique_ptr<Block> UniformNoise::Make(const BlockArgs& args) {
  return std::make_unique<UniformNoise>(args.id(), args.Channels(kAmplitude.name),
                                        args.Real(SeedParam().name), CheckedPeriod(args));
}

void UniformNoise::CalcOutput(const BlockContext& c, int, double* y) const {
  const double* amplitude = c.parameter(amplitude_);
  const double* u = c.discrete_state();
  for (int i = 0; i < width(); ++i) y[i] = amplitude[i] * (2.0 * u[i] - 1.0);
}

}  // namespace blockflow
