#include "blockflow/blocks/continuous/integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "blockflow/blocks/kernels/integrator.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kInitial{.name = "initial",
                         .type = ParamType::kChannels,
                         .unit = "any",
                         .default_value = "0",
                         .doc = "x(0)"};
const ParamSpec kLower{.name = "lower",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .doc = "lower limit (none by default)"};
const ParamSpec kUpper{.name = "upper",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .doc = "upper limit (none by default)"};
const ParamSpec kReset{.name = "reset",
                       .type = ParamType::kChoice,
                       .default_value = "none",
                       .choices = {"none", "rising", "falling", "either"},
                       .doc = "reset x to its initial condition when the port `reset` crosses zero this way"};
const ParamSpec kInitialSource{.name = "initial_source",
                               .type = ParamType::kChoice,
                               .default_value = "internal",
                               .choices = {"internal", "external"},
                               .doc = "internal: the parameter initial; external: the port x0"};

}  // namespace

Integrator::Integrator(std::string name, std::vector<double> initial,
                       std::vector<double> lower, std::vector<double> upper, Options options)
    : Block(std::move(name), "integrator"), width_(static_cast<int>(initial.size())),
      options_(options) {
  initial = CheckedParameter(kInitial, std::move(initial));
  // No limit is an infinite one, which no rule admits: the limits are
  // declared by name, and checked against each other and initial here.
  if (lower.size() == 1) lower.assign(width_, lower[0]);
  if (upper.size() == 1) upper.assign(width_, upper[0]);
  if (lower.size() != initial.size() || upper.size() != initial.size())
    FailParameter(lower.size() != initial.size() ? kLower : kUpper, ErrorKind::kWidthMismatch,
                  "expected 1 value or one per channel of initial");
  for (int i = 0; i < width_; ++i) {
    if (!(lower[i] <= upper[i]))
      FailParameter(kLower, ErrorKind::kOutOfRange,
                    "is above upper in channel " + std::to_string(i));
    if (!(initial[i] >= lower[i] && initial[i] <= upper[i]))
      FailParameter(kInitial, ErrorKind::kOutOfRange,
                    "lies outside [lower, upper] in channel " + std::to_string(i));
    limited_ = limited_ || std::isfinite(lower[i]) || std::isfinite(upper[i]);
  }
  initial_ = DeclareParameter(kInitial, std::move(initial));
  lower_ = DeclareParameter(kLower.name, std::move(lower));
  upper_ = DeclareParameter(kUpper.name, std::move(upper));
  DeclareInputPort("u", width_);
  if (options_.reset != Reset::kNone) reset_port_ = DeclareInputPort("reset", 1);
  if (options_.external_initial) x0_port_ = DeclareInputPort("x0", width_);
  DeclareOutputPort("y", width_, /* feedthrough = */ {});
  DeclareContinuousState(width_, initial_);
  DeclareSampleTime(SampleTime::Continuous());
  std::vector<int> directions;
  if (options_.reset != Reset::kNone)
    directions.push_back(options_.reset == Reset::kRising ? 1 : options_.reset == Reset::kFalling ? -1 : 0);
  limit_g_ = static_cast<int>(directions.size());
  if (limited_) directions.insert(directions.end(), 2 * width_, 0);
  // An external initial condition is read once at t = 0 (UpdateModes), so
  // it needs the modes' call even without limits or reset.
  if (!directions.empty() || options_.external_initial)
    DeclareZeroCrossings(std::move(directions), limited_ ? width_ : 0, options_.locate_crossings);
}

BlockDescriptor Integrator::Describe() {
  BlockDescriptor d;
  d.type = "integrator";
  d.summary = "Continuous integrator, with optional limits, reset and external initial condition";
  d.equations = "x' = u (0 while held at a limit),  y = clamp(x, lower, upper)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kInitial, kLower, kUpper, kReset, kInitialSource, ZeroCrossingParam()};
  d.inputs = {{.name = "u", .width = "width", .doc = "the derivative"},
              {.name = "reset", .width = "1", .doc = "only with reset: the signal whose crossing resets x"},
              {.name = "x0", .width = "width",
               .doc = "only with initial_source: external: the initial condition"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "the integral"}};
  return d;
}

std::unique_ptr<Block> Integrator::Make(const BlockArgs& args) {
  const int n = args.width();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lower =
      args.Has(kLower.name) ? args.Channels(kLower.name) : std::vector<double>(n, -inf);
  std::vector<double> upper =
      args.Has(kUpper.name) ? args.Channels(kUpper.name) : std::vector<double>(n, inf);
  Options o;
  const std::string reset = args.Choice(kReset.name);
  o.reset = reset == "rising" ? Reset::kRising : reset == "falling" ? Reset::kFalling
            : reset == "either" ? Reset::kEither : Reset::kNone;
  o.external_initial = args.Choice(kInitialSource.name) == "external";
  o.locate_crossings = ZeroCrossingLocated(args);
  return std::make_unique<Integrator>(args.id(), args.Channels(kInitial.name), std::move(lower),
                                      std::move(upper), o);
}

void Integrator::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::IntegratorOutput(width_, c.parameter(lower_), c.parameter(upper_), c.continuous_state(), y);
}

void Integrator::CalcDerivatives(const BlockContext& c, double* xdot) const {
  kernels::IntegratorDerivatives(width_, limited_, c.input(0), limited_ ? c.mode() : nullptr, xdot);
}

namespace {

// The batched calls (engine/rhs_batch.h) of an integrator whose
// derivatives need no modes (no limits): item.k its lower limits, followed
// by its upper ones, a the width; kWidth > 0 fixes it at compile time.
template <bool kOut, bool kDer, int kWidth>
void Batch(const RhsItem* items, int n, double, const double* x, double* xdot) noexcept {
  for (int i = 0; i < n; ++i) {
    const RhsItem& it = items[i];
    const int width = kWidth > 0 ? kWidth : it.a;
    if constexpr (kOut) kernels::IntegratorOutput(width, it.k, it.k + width, x + it.x, it.y);
    if constexpr (kDer) kernels::IntegratorDerivatives(width, false, it.u, nullptr, xdot + it.x);
  }
}

template <bool kOut, bool kDer>
RhsBatchFn Pick(int width) {
  return width == 1 ? &Batch<kOut, kDer, 1> : &Batch<kOut, kDer, 0>;
}

}  // namespace

RhsBatch Integrator::RhsBatchFor(const BlockContext& c, const int*, int n, bool derivatives) const {
  // The limits must lie one after the other in the context (they do: they
  // are declared so), and a limited one's derivatives read its modes.
  const double* lower = c.parameter(lower_);
  if (c.parameter(upper_) != lower + width_ || (derivatives && limited_)) return {};
  RhsBatchFn fn = n > 0 && derivatives ? Pick<true, true>(width_)
                  : n > 0              ? Pick<true, false>(width_)
                  : derivatives        ? Pick<false, true>(width_)
                                       : nullptr;
  return {fn, lower, width_, 0};
}

bool Integrator::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/integrator.h");
  code.Statement("blockflow::kernels::IntegratorOutput(" + BlockCode::Int(width_) + ", " + code.parameter(lower_) +
                 ", " + code.parameter(upper_) + ", " + code.state() + ", " + code.output(0) + ")");
  return true;
}

bool Integrator::EmitDerivatives(BlockCode& code) const {
  code.UseKernel("blocks/kernels/integrator.h");
  code.Statement("blockflow::kernels::IntegratorDerivatives(" + BlockCode::Int(width_) + ", " +
                 BlockCode::Bool(limited_) + ", " + code.input(0) + ", " +
                 (limited_ ? code.mode() : std::string("nullptr")) + ", " + code.derivative() + ")");
  return true;
}

void Integrator::CalcZeroCrossings(const BlockContext& c, double* g) const {
  if (reset_port_ >= 0) g[0] = c.input(reset_port_)[0];
  if (!limited_) return;
  const double* x = c.continuous_state();
  const double* u = c.input(0);
  const double* lo = c.parameter(lower_);
  const double* hi = c.parameter(upper_);
  const double* mode = c.mode();
  // Free: x reaching a limit. Held: u turning back, away from it. An
  // infinite limit is never reached.
  auto distance = [](double x, double limit) { return std::isfinite(limit) ? x - limit : -1.0; };
  for (int i = 0; i < width_; ++i) {
    double* gi = g + limit_g_ + 2 * i;
    gi[0] = mode[i] < 0.0 ? u[i] : std::isfinite(lo[i]) ? x[i] - lo[i] : 1.0;
    gi[1] = mode[i] > 0.0 ? u[i] : distance(x[i], hi[i]);
  }
}

namespace {
// Held at a limit (+1 upper, -1 lower) when x is on it and u pushes it out.
double LimitMode(double x, double u, double lo, double hi) {
  return (x >= hi && u > 0.0) ? 1.0 : (x <= lo && u < 0.0) ? -1.0 : 0.0;
}
}  // namespace

void Integrator::Restart(const BlockContext& c, double* mode, double* x) const {
  const double* x0 = x0_port_ >= 0 ? c.input(x0_port_) : c.parameter(initial_);
  const bool scalar = x0_port_ < 0 && parameter(initial_).value.size() == 1;
  const double* lo = c.parameter(lower_);
  const double* hi = c.parameter(upper_);
  const double* u = c.input(0);
  for (int i = 0; i < width_; ++i) {
    x[i] = std::clamp(scalar ? x0[0] : x0[i], lo[i], hi[i]);
    if (limited_) mode[i] = LimitMode(x[i], u[i], lo[i], hi[i]);
  }
}

void Integrator::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const {
  if (!crossed) {
    // t = 0: the state is the initial condition already, unless it is
    // external; the modes follow it.
    if (x0_port_ >= 0) {
      Restart(c, mode, x);
    } else if (limited_) {
      const double* lo = c.parameter(lower_);
      const double* hi = c.parameter(upper_);
      const double* u = c.input(0);
      for (int i = 0; i < width_; ++i)
        mode[i] = LimitMode(x[i], u[i], lo[i], hi[i]);
    }
    return;
  }
  if (reset_port_ >= 0 && crossed[0] != 0) {
    Restart(c, mode, x);
    return;
  }
  if (!limited_) return;
  const double* lo = c.parameter(lower_);
  const double* hi = c.parameter(upper_);
  for (int i = 0; i < width_; ++i) {
    const int* ci = crossed + limit_g_ + 2 * i;
    if (mode[i] == 0.0) {
      // x reached a limit: held there, exactly on it.
      if (ci[1] > 0) {
        mode[i] = 1.0;
        x[i] = hi[i];
      } else if (ci[0] < 0) {
        mode[i] = -1.0;
        x[i] = lo[i];
      }
    } else if (mode[i] > 0.0 && ci[1] < 0) {
      mode[i] = 0.0;  // u turned negative: x leaves the upper limit
    } else if (mode[i] < 0.0 && ci[0] > 0) {
      mode[i] = 0.0;
    }
  }
}

}  // namespace blockflow
