#include "blockflow/blocks/sources/random_source.h"

#include <cmath>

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

RandomSource::RandomSource(std::string name, std::string type, int width, double seed,
                           double period)
    : Block(std::move(name), std::move(type)), width_(width), period_(period) {
  seed_ = DeclareParameter(SeedParam(), seed);
  DeclareOutputPort("y", width_, {});
  DeclareDiscreteState(width_);
  DeclareSampleTime(SampleTime::Discrete(period));
}

const ParamSpec& RandomSource::SeedParam() {
  static const ParamSpec seed{.name = "seed",
                              .type = ParamType::kInt,
                              .default_value = "23341",
                              .constraint = Constraint::Range(0, kMaxSeed),
                              .doc = "MT19937 seed, an integer in [0, 2^32)"};
  return seed;
}

double RandomSource::CheckedPeriod(const BlockArgs& args) {
  SampleTime st = args.sample_time();
  if (!st.is_discrete() || st.offset != 0.0)
    args.Fail("sample_time", ErrorKind::kSampleTime, "must be a period > 0");
  return st.period;
}

std::unique_ptr<AbstractState> RandomSource::AllocateAbstractState() const {
  return std::make_unique<Generator>();
}

void RandomSource::SetInitialState(const BlockContext& c, double*, double* xd0,
                                   AbstractState* abstract) const {
  PortableRandom& random = static_cast<Generator*>(abstract)->random;
  random.Seed(static_cast<std::uint32_t>(c.scalar_parameter(seed_)));
  for (int i = 0; i < width_; ++i) xd0[i] = Draw(random);
}

void RandomSource::CalcDiscreteUpdate(const BlockContext&, double* xd_next,
                                      AbstractState* abstract) const {
  PortableRandom& random = static_cast<Generator*>(abstract)->random;
  for (int i = 0; i < width_; ++i) xd_next[i] = Draw(random);
}

}  // namespace blockflow
