#include "blocks/band_limited_noise.h"

#include <cmath>

#include "engine/random.h"

namespace blockflow {

namespace {
struct Generator final : AbstractState {
  PortableRandom random;
  std::unique_ptr<AbstractState> Clone() const override {
    return std::make_unique<Generator>(*this);
  }
};
constexpr double kMaxSeed = 4294967295.0;
}  // namespace

BandLimitedNoise::BandLimitedNoise(std::string name, std::vector<double> power, double seed,
                                   double period)
    : Block(std::move(name), "band_limited_noise"),
      width_(static_cast<int>(power.size())), period_(period) {
  power_ = DeclareParameter("power", std::move(power));
  seed_ = DeclareParameter("seed", {seed});
  DeclareOutputPort("y", width_, {});
  DeclareDiscreteState(width_);
  DeclareSampleTime(SampleTime::Discrete(period));
}

BlockDescriptor BandLimitedNoise::Describe() {
  BlockDescriptor d;
  d.type = "band_limited_noise";
  d.summary = "Band-limited white noise on the portable random stream";
  d.equations = "y = sqrt(power / Tn) z, z ~ N(0, 1) drawn per channel at each hit";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      {"power", ParamType::kChannels, "", "1", false, Constraint::NonNegative(), {},
       "noise power (the height of the power spectral density)"},
      {"seed", ParamType::kReal, "", "23341", false, Constraint::Range(0, kMaxSeed), {},
       "MT19937 seed, an integer in [0, 2^32)"},
      SampleTimeParam("0.02", "Tn, the period of the draws, in s"),
  };
  d.outputs = {{"y", "width", false, "the noise"}};
  return d;
}

std::unique_ptr<Block> BandLimitedNoise::Make(const BlockArgs& args) {
  const double seed = args.Real("seed");
  if (seed != std::floor(seed)) args.Fail("seed", ErrorKind::kBadValue, "must be an integer");
  SampleTime st = args.sample_time();
  if (!st.is_discrete() || st.offset != 0.0)
    args.Fail("sample_time", ErrorKind::kSampleTime, "must be a period Tn > 0");
  return std::make_unique<BandLimitedNoise>(args.id(), args.Channels("power"), seed, st.period);
}

std::unique_ptr<AbstractState> BandLimitedNoise::AllocateAbstractState() const {
  return std::make_unique<Generator>();
}

void BandLimitedNoise::SetInitialState(const BlockContext& c, double*, double* xd0,
                                       AbstractState* abstract) const {
  PortableRandom& random = static_cast<Generator*>(abstract)->random;
  random.Seed(static_cast<std::uint32_t>(c.scalar_parameter(seed_)));
  for (int i = 0; i < width_; ++i) xd0[i] = random.Normal();
}

void BandLimitedNoise::CalcOutput(const BlockContext& c, int, double* y) const {
  const double* power = c.parameter(power_);
  const double* z = c.discrete_state();
  for (int i = 0; i < width_; ++i) y[i] = std::sqrt(power[i] / period_) * z[i];
}

void BandLimitedNoise::CalcDiscreteUpdate(const BlockContext&, double* xd_next,
                                          AbstractState* abstract) const {
  PortableRandom& random = static_cast<Generator*>(abstract)->random;
  for (int i = 0; i < width_; ++i) xd_next[i] = random.Normal();
}

}  // namespace blockflow
