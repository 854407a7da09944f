#include "blockflow/blocks/nonlinear/rate_limiter.h"

#include <algorithm>

namespace blockflow {

namespace {
const ParamSpec kRising{.name = "rising",
                        .type = ParamType::kChannels,
                        .unit = "any",
                        .default_value = "1",
                        .constraint = Constraint::NonNegative(),
                        .doc = "rising slew rate R, per second (>= 0)"};
const ParamSpec kFalling{.name = "falling",
                         .type = ParamType::kChannels,
                         .unit = "any",
                         .default_value = "-1",
                         .doc = "falling slew rate F, per second (<= 0)"};
const ParamSpec kInitial{.name = "initial",
                         .type = ParamType::kChannels,
                         .unit = "any",
                         .default_value = "0",
                         .doc = "the output before the first sample, y[-1]"};
}  // namespace

RateLimiter::RateLimiter(std::string name, Rates rates, int width, SampleTime sample_time)
    : Block(std::move(name), "rate_limiter"), width_(width), period_(sample_time.period) {
  if (!sample_time.is_discrete())
    FailParameter("sample_time", ErrorKind::kSampleTime,
                  "a rate_limiter is discrete: give it a period in s, not '" + sample_time.ToString() +
                      "'");
  rising_ = DeclareParameter(kRising, std::move(rates.rising), width);
  falling_ = DeclareParameter(kFalling, std::move(rates.falling), width);
  initial_ = DeclareParameter(kInitial, std::move(rates.initial), width);
  for (int i = 0; i < width; ++i)
    if (!(parameter(falling_).value[i] <= 0.0))
      FailParameter(kFalling, ErrorKind::kOutOfRange,
                    "must be <= 0 (a falling rate), got " + std::to_string(parameter(falling_).value[i]) +
                        " in channel " + std::to_string(i));
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
  DeclareDiscreteState(width, initial_);
  DeclareSampleTime(sample_time);
}

BlockDescriptor RateLimiter::Describe() {
  BlockDescriptor d;
  d.type = "rate_limiter";
  d.summary = "Limit the rate of change of a signal (discrete)";
  d.equations =
      "y[k] = y[k-1] + clamp(u[k] - y[k-1], falling Ts, rising Ts),  y[-1] = initial,  Ts = sample_time "
      "(Simulink's discrete mode: rate = (u[k] - y[k-1]) / Ts against rising and falling)";
  d.width_rule = WidthRule::kFromInput;
  ParamSpec st = SampleTimeParam("", "the period Ts in s, or [period, offset]");
  st.required = true;
  d.params = {kRising, kFalling, kInitial, st};
  d.inputs = {{.name = "u", .width = "width"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "the rate-limited signal"}};
  return d;
}

std::unique_ptr<Block> RateLimiter::Make(const BlockArgs& args) {
  Rates rates{args.Channels(kRising.name), args.Channels(kFalling.name), args.Channels(kInitial.name)};
  return std::make_unique<RateLimiter>(args.id(), std::move(rates), args.width(), args.sample_time());
}

void RateLimiter::CalcOutput(const BlockContext& c, int, double* y) const {
  const double* u = c.input(0);
  const double* previous = c.discrete_state();
  const double* rising = c.parameter(rising_);
  const double* falling = c.parameter(falling_);
  // max then min rather than std::clamp: an override that puts falling
  // above rising stays defined (rising wins).
  for (int i = 0; i < width_; ++i)
    y[i] = previous[i] + std::min(std::max(u[i] - previous[i], falling[i] * period_), rising[i] * period_);
}

void RateLimiter::CalcDiscreteUpdate(const BlockContext& c, double* xd_next, AbstractState*) const {
  CalcOutput(c, 0, xd_next);
}

}  // namespace blockflow
