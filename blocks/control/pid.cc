#include "blockflow/blocks/control/pid.h"

#include "blockflow/blocks/nonlinear/dead_zone.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kForm{.name = "form",
                      .type = ParamType::kChoice,
                      .default_value = "parallel",
                      .choices = {"parallel", "ideal"},
                      .doc = "parallel: u = P e + I/s e + D N s/(s+N) e; "
                             "ideal: u = P (e + I/s e + D N s/(s+N) e)"};
const ParamSpec kP{.name = "P",
                   .type = ParamType::kChannels,
                   .default_value = "1",
                   .doc = "proportional gain"};
const ParamSpec kI{.name = "I",
                   .type = ParamType::kChannels,
                   .unit = "1/s",
                   .default_value = "1",
                   .doc = "integral gain (parallel: times the units of u/e)"};
const ParamSpec kD{.name = "D",
                   .type = ParamType::kChannels,
                   .unit = "s",
                   .default_value = "0",
                   .doc = "derivative gain (parallel: times the units of u/e)"};
const ParamSpec kN{.name = "N",
                   .type = ParamType::kChannels,
                   .unit = "1/s",
                   .default_value = "100",
                   .constraint = Constraint::Positive(),
                   .doc = "derivative filter coefficient: the filter's pole at -N "
                          "(discrete forward Euler with D != 0: N Ts < 2)"};
const ParamSpec kB{.name = "b",
                   .type = ParamType::kChannels,
                   .default_value = "1",
                   .doc = "setpoint weight of the proportional term: e_p = b r - y"};
const ParamSpec kC{.name = "c",
                   .type = ParamType::kChannels,
                   .default_value = "1",
                   .doc = "setpoint weight of the derivative term: e_d = c r - y"};
const ParamSpec kLower{.name = "lower",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .doc = "lower output limit (none by default)"};
const ParamSpec kUpper{.name = "upper",
                       .type = ParamType::kChannels,
                       .unit = "any",
                       .doc = "upper output limit (none by default; > lower)"};
const ParamSpec kAntiWindup{.name = "anti_windup",
                            .type = ParamType::kChoice,
                            .default_value = "none",
                            .choices = {"none", "clamping", "back_calculation"},
                            .doc = "what the integrator does while u is limited (needs a limit)"};
const ParamSpec kKb{.name = "Kb",
                    .type = ParamType::kChannels,
                    .unit = "1/s",
                    .default_value = "1",
                    .constraint = Constraint::NonNegative(),
                    .doc = "back-calculation gain: xi' = I e_i + Kb (u - v)"};
const ParamSpec kReset{.name = "reset",
                       .type = ParamType::kChoice,
                       .default_value = "none",
                       .choices = {"none", "rising"},
                       .doc = "rising: the port `reset` returns both states to their initial "
                              "values when it rises through zero"};
const ParamSpec kInitialIntegrator{.name = "initial_integrator",
                                   .type = ParamType::kChannels,
                                   .unit = "any",
                                   .default_value = "0",
                                   .doc = "the integrator's output xi at the start and at a reset"};
const ParamSpec kInitialFilter{.name = "initial_filter",
                               .type = ParamType::kChannels,
                               .unit = "any",
                               .default_value = "0",
                               .doc = "the filter state xf (d = N (D e_d - xf)) at the start and "
                                      "at a reset"};
const ParamSpec kIntegratorMethod{.name = "integrator_method",
                                  .type = ParamType::kChoice,
                                  .default_value = "forward_euler",
                                  .choices = {"forward_euler", "backward_euler", "trapezoidal"},
                                  .doc = "discrete only: Ts/(z-1), Ts z/(z-1) or Ts/2 (z+1)/(z-1)"};
const ParamSpec kFilterMethod{.name = "filter_method",
                              .type = ParamType::kChoice,
                              .default_value = "forward_euler",
                              .choices = {"forward_euler", "backward_euler", "trapezoidal"},
                              .doc = "discrete only: F in N / (1 + N F(z)), as integrator_method"};

// The share of w[k] a discrete integrator's output takes at hit k.
double Alpha(Pid::Method m) {
  return m == Pid::Method::kForwardEuler ? 0.0 : m == Pid::Method::kBackwardEuler ? 1.0 : 0.5;
}

Pid::Method MethodFrom(const std::string& name) {
  return name == "backward_euler" ? Pid::Method::kBackwardEuler
         : name == "trapezoidal"  ? Pid::Method::kTrapezoidal
                                  : Pid::Method::kForwardEuler;
}

// No limit is an infinite one.
std::vector<double> Limit(std::vector<double> values, int width, double none) {
  if (values.empty()) return std::vector<double>(width, none);
  if (values.size() == 1) values.assign(width, values[0]);
  return values;
}

}  // namespace

Pid::Pid(std::string name, Gains gains, Options options, int width, SampleTime sample_time)
    : Block(std::move(name), "pid"), width_(width), options_(options),
      discrete_(sample_time.is_discrete()) {
  if (width < 1) throw std::invalid_argument("a pid needs width >= 1");
  if (!sample_time.is_continuous() && !discrete_)
    FailParameter("sample_time", ErrorKind::kSampleTime,
                  "a pid is continuous or discrete with a period, not " + sample_time.ToString());
  if (discrete_ && !(sample_time.period > 0.0 && std::isfinite(sample_time.period)))
    FailParameter("sample_time", ErrorKind::kSampleTime, "a discrete pid needs a sample period > 0");
  period_ = sample_time.period;
  p_ = DeclareParameter(kP, std::move(gains.p), width);
  i_ = DeclareParameter(kI, std::move(gains.i), width);
  d_ = DeclareParameter(kD, std::move(gains.d), width);
  n_ = DeclareParameter(kN, std::move(gains.n), width);
  b_ = DeclareParameter(kB, std::move(gains.b), width);
  c_ = DeclareParameter(kC, std::move(gains.c), width);
  kb_ = DeclareParameter(kKb, std::move(gains.kb), width);
  initial_integrator_ = DeclareParameter(kInitialIntegrator, std::move(gains.initial_integrator), width);
  initial_filter_ = DeclareParameter(kInitialFilter, std::move(gains.initial_filter), width);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lower = Limit(std::move(gains.lower), width, -inf);
  std::vector<double> upper = Limit(std::move(gains.upper), width, inf);
  if (static_cast<int>(lower.size()) != width || static_cast<int>(upper.size()) != width)
    FailParameter(static_cast<int>(lower.size()) != width ? kLower : kUpper,
                  ErrorKind::kWidthMismatch, "expected 1 value or width = " + std::to_string(width));
  for (int i = 0; i < width; ++i) {
    if (std::isnan(lower[i]) || std::isnan(upper[i]) || lower[i] == inf || upper[i] == -inf)
      FailParameter(std::isnan(lower[i]) || lower[i] == inf ? kLower : kUpper,
                    ErrorKind::kOutOfRange, "is not a limit in channel " + std::to_string(i));
    if (!(lower[i] < upper[i]))
      FailParameter(kLower, ErrorKind::kOutOfRange,
                    "must be below upper in channel " + std::to_string(i));
    limited_ = limited_ || std::isfinite(lower[i]) || std::isfinite(upper[i]);
  }
  if (options_.anti_windup != AntiWindup::kNone && !limited_)
    FailParameter(kAntiWindup, ErrorKind::kOutOfRange,
                  "needs an output limit (lower or upper): without one u is never limited");
  if (options_.anti_windup == AntiWindup::kBackCalculation && options_.form == Form::kIdeal)
    for (int i = 0; i < width; ++i)
      if (!(parameter(p_).value[i] > 0.0))
        FailParameter(kP, ErrorKind::kOutOfRange,
                      "must be > 0 with form ideal and back_calculation (the tracking loop's "
                      "gain is P Kb), got " + std::to_string(parameter(p_).value[i]) +
                          " in channel " + std::to_string(i));
  // A filter that carries nothing (D = 0, from rest) may be unstable.
  if (discrete_ && options_.filter_method == Method::kForwardEuler)
    for (int i = 0; i < width; ++i)
      if ((parameter(d_).value[i] != 0.0 || parameter(initial_filter_).value[i] != 0.0) &&
          !(parameter(n_).value[i] * period_ < 2.0))
        FailParameter(kN, ErrorKind::kOutOfRange,
                      "N * sample_time must be < 2 with filter_method forward_euler (the filter's "
                      "pole 1 - N Ts lies outside the unit circle), got " +
                          std::to_string(parameter(n_).value[i] * period_) + " in channel " +
                          std::to_string(i));
  lower_ = DeclareParameter(kLower.name, std::move(lower));
  upper_ = DeclareParameter(kUpper.name, std::move(upper));

  r_port_ = DeclareInputPort("r", width);
  y_port_ = DeclareInputPort("y", width, /* optional = */ true);
  if (options_.reset) reset_port_ = DeclareInputPort("reset", 1);
  std::vector<int> feedthrough{r_port_, y_port_};
  if (discrete_ && options_.reset) feedthrough.push_back(reset_port_);
  DeclareOutputPort("u", width, feedthrough);
  if (discrete_) {
    DeclareDiscreteState(2 * width + (options_.reset ? 1 : 0));
  } else {
    DeclareContinuousState(2 * width);
    std::vector<int> directions;
    if (options_.reset) directions.push_back(1);
    limit_g_ = static_cast<int>(directions.size());
    per_channel_ = options_.anti_windup == AntiWindup::kClamping ? 3 : 2;
    if (limited_) directions.insert(directions.end(), per_channel_ * width, 0);
    if (!directions.empty())
      DeclareZeroCrossings(std::move(directions), limited_ ? 2 * width : 0,
                           options_.locate_crossings);
  }
  DeclareSampleTime(sample_time);
}

BlockDescriptor Pid::Describe() {
  BlockDescriptor d;
  d.type = "pid";
  d.summary = "PID controller (parallel or ideal, filtered derivative, setpoint weights, "
              "limits, anti-windup, reset), continuous or discrete";
  d.equations =
      "e_p = b r - y,  e_i = r - y,  e_d = c r - y\n"
      "continuous: d = N (D e_d - xf),  xf' = d          (d = D N s/(s+N) e_d)\n"
      "  parallel: v = P e_p + xi + d,   ideal: v = P (e_p + xi + d)\n"
      "  u = clamp(v, lower, upper)\n"
      "  xi' = I e_i                     (anti_windup: none)\n"
      "  xi' = 0 while u is at a limit and g I e_i pushes v past it, else I e_i   "
      "(clamping; g = 1 parallel, P ideal)\n"
      "  xi' = I e_i + Kb (u - v)        (back_calculation)\n"
      "  reset rising through 0: xi = initial_integrator, xf = initial_filter\n"
      "discrete (period Ts): integrator I F_i(z), filter D N / (1 + N F_f(z)),\n"
      "  F = Ts/(z-1) forward_euler, Ts z/(z-1) backward_euler, Ts/2 (z+1)/(z-1) trapezoidal"
      "  (alpha = 0, 1, 1/2):\n"
      "  d[k] = N (D e_d[k] - f[k]) / (1 + alpha_f N Ts),  f[k+1] = f[k] + Ts d[k]\n"
      "  v[k] = P e_p + s[k] + alpha_i Ts w[k] + d[k]  (ideal: P (e_p + ... + d[k])),  "
      "s[k+1] = s[k] + Ts w[k]\n"
      "  w[k] = I e_i[k]; clamping: 0 when v with w = I e_i lies past a limit and g I e_i "
      "pushes it further;\n"
      "  back_calculation: w = I e_i + Kb (u - v), solved exactly: v = (v0 + kappa limit) / "
      "(1 + kappa), kappa = g alpha_i Ts Kb\n"
      "  reset: a rising edge at a hit starts that hit from the initial states";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kForm,
              kP,
              kI,
              kD,
              kN,
              kB,
              kC,
              kLower,
              kUpper,
              kAntiWindup,
              kKb,
              kReset,
              kInitialIntegrator,
              kInitialFilter,
              kIntegratorMethod,
              kFilterMethod,
              SampleTimeParam("", "continuous by default, or the period Ts in s "
                                  "(or [period, offset]) of a discrete pid"),
              ZeroCrossingParam()};
  d.inputs = {{.name = "r", .width = "width", .doc = "reference"},
              {.name = "y", .width = "width", .optional = true,
               .doc = "measurement (unconnected: 0, so that r is the error)"},
              {.name = "reset", .width = "1", .doc = "only with reset: rising; resets the states"}};
  d.outputs = {{.name = "u", .width = "width",
                .doc = "the control, limited; feeds through from r and y (discrete: and reset)"}};
  return d;
}

std::unique_ptr<Block> Pid::Make(const BlockArgs& args) {
  SampleTime st = args.Has("sample_time") ? args.sample_time() : SampleTime::Continuous();
  if (!st.is_continuous() && !st.is_discrete())
    args.Fail("sample_time", ErrorKind::kSampleTime,
              "a pid is continuous (no sample_time) or discrete with a period > 0, not '" +
                  st.ToString() + "'");
  Gains g;
  g.p = args.Channels(kP.name);
  g.i = args.Channels(kI.name);
  g.d = args.Channels(kD.name);
  g.n = args.Channels(kN.name);
  g.b = args.Channels(kB.name);
  g.c = args.Channels(kC.name);
  if (args.Has(kLower.name)) g.lower = args.Channels(kLower.name);
  if (args.Has(kUpper.name)) g.upper = args.Channels(kUpper.name);
  g.kb = args.Channels(kKb.name);
  g.initial_integrator = args.Channels(kInitialIntegrator.name);
  g.initial_filter = args.Channels(kInitialFilter.name);
  Options o;
  o.form = args.Choice(kForm.name) == "ideal" ? Form::kIdeal : Form::kParallel;
  const std::string aw = args.Choice(kAntiWindup.name);
  o.anti_windup = aw == "clamping"           ? AntiWindup::kClamping
                  : aw == "back_calculation" ? AntiWindup::kBackCalculation
                                             : AntiWindup::kNone;
  o.reset = args.Choice(kReset.name) == "rising";
  o.integrator_method = MethodFrom(args.Choice(kIntegratorMethod.name));
  o.filter_method = MethodFrom(args.Choice(kFilterMethod.name));
  o.locate_crossings = ZeroCrossingLocated(args);
  return std::make_unique<Pid>(args.id(), std::move(g), o, args.width(), st);
}

Pid::Channel Pid::Signals(const BlockContext& c, int i, double xf) const {
  const kernels::PidChannelSignals k = kernels::PidSignals(
      options_.form == Form::kIdeal, discrete_, Alpha(options_.filter_method), period_, c.input(r_port_)[i],
      c.input(y_port_)[i], c.parameter(p_)[i], c.parameter(i_)[i], c.parameter(d_)[i], c.parameter(n_)[i],
      c.parameter(b_)[i], c.parameter(c_)[i], xf);
  Channel s;
  s.e_i = k.e_i;
  s.a = k.a;
  s.g = k.g;
  s.d = k.d;
  s.w = k.w;
  s.push = k.push;
  return s;
}

void Pid::DiscreteHit(const BlockContext& c, int i, double s, double f, double* u,
                      double* s_next, double* f_next) const {
  const Channel sg = Signals(c, i, f);
  const double lo = c.parameter(lower_)[i];
  const double hi = c.parameter(upper_)[i];
  const double alpha = Alpha(options_.integrator_method);
  const double w_free = sg.w;
  const double v0 = sg.V(s + alpha * period_ * w_free);
  double w = w_free, v = v0;
  if (options_.anti_windup == AntiWindup::kClamping) {
    const double push = sg.g * w_free;
    if ((v0 > hi && push > 0.0) || (v0 < lo && push < 0.0)) {
      w = 0.0;
      v = sg.a + sg.g * s;
    }
  } else if (options_.anti_windup == AntiWindup::kBackCalculation) {
    const double kb = c.parameter(kb_)[i];
    const double kappa = sg.g * alpha * period_ * kb;
    if (v0 > hi) v = (v0 + kappa * hi) / (1.0 + kappa);
    else if (v0 < lo) v = (v0 + kappa * lo) / (1.0 + kappa);
    w = w_free + kb * (std::clamp(v, lo, hi) - v);
  }
  *u = std::clamp(v, lo, hi);
  *s_next = s + period_ * w;
  *f_next = f + period_ * sg.d;
}

bool Pid::ResetRises(const BlockContext& c) const {
  if (reset_port_ < 0) return false;
  const double before = c.discrete_state()[2 * width_];
  const double now = c.input(reset_port_)[0];
  return (before <= 0.0 && now > 0.0) || (before < 0.0 && now >= 0.0);
}

void Pid::DiscreteHits(const BlockContext& c, double* u, double* xd_next) const {
  const double* xd = c.discrete_state();
  const bool reset = ResetRises(c);
  const double* xi0 = c.parameter(initial_integrator_);
  const double* xf0 = c.parameter(initial_filter_);
  for (int i = 0; i < width_; ++i) {
    double u_i, s_next, f_next;
    DiscreteHit(c, i, reset ? xi0[i] : xd[2 * i], reset ? xf0[i] : xd[2 * i + 1], &u_i, &s_next, &f_next);
    if (u) u[i] = u_i;
    if (xd_next) {
      xd_next[2 * i] = s_next;
      xd_next[2 * i + 1] = f_next;
    }
  }
}

void Pid::CalcOutput(const BlockContext& c, int, double* u) const {
  if (discrete_) return DiscreteHits(c, u, nullptr);
  kernels::PidOutput(width_, options_.form == Form::kIdeal, limited_, KernelGains(c), c.input(r_port_),
                     c.input(y_port_), limited_ ? c.mode() : nullptr, c.continuous_state(), u);
}

void Pid::CalcDerivatives(const BlockContext& c, double* xdot) const {
  if (discrete_) return;
  kernels::PidDerivatives(width_, options_.form == Form::kIdeal, static_cast<int>(options_.anti_windup),
                          KernelGains(c), c.input(r_port_), c.input(y_port_), limited_ ? c.mode() : nullptr,
                          c.continuous_state(), xdot);
}

kernels::PidGains Pid::KernelGains(const BlockContext& c) const {
  return {c.parameter(p_), c.parameter(i_),     c.parameter(d_),     c.parameter(n_), c.parameter(b_),
          c.parameter(c_), c.parameter(lower_), c.parameter(upper_), c.parameter(kb_)};
}

std::string Pid::KernelArguments(const BlockCode& code) const {
  std::string gains = "blockflow::kernels::PidGains{";
  for (int p : {p_, i_, d_, n_, b_, c_, lower_, upper_, kb_}) gains += code.parameter(p) + (p == kb_ ? "}" : ", ");
  return gains + ", " + code.input(r_port_) + ", " + code.input(y_port_) + ", " +
         (limited_ ? code.mode() : std::string("nullptr")) + ", " + code.state();
}

bool Pid::EmitOutput(BlockCode& code, int) const {
  if (discrete_) return false;
  code.UseKernel("blocks/kernels/pid.h");
  code.Statement("blockflow::kernels::PidOutput(" + BlockCode::Int(width_) + ", " +
                 BlockCode::Bool(options_.form == Form::kIdeal) + ", " + BlockCode::Bool(limited_) + ", " +
                 KernelArguments(code) + ", " + code.output(0) + ")");
  return true;
}

bool Pid::EmitDerivatives(BlockCode& code) const {
  if (discrete_) return true;  // no continuous state: nothing to compute
  code.UseKernel("blocks/kernels/pid.h");
  code.Statement("blockflow::kernels::PidDerivatives(" + BlockCode::Int(width_) + ", " +
                 BlockCode::Bool(options_.form == Form::kIdeal) + ", " +
                 BlockCode::Int(static_cast<int>(options_.anti_windup)) + ", " + KernelArguments(code) + ", " +
                 code.derivative() + ")");
  return true;
}

void Pid::CalcDiscreteUpdate(const BlockContext& c, double* xd_next, AbstractState*) const {
  if (!discrete_) return;
  DiscreteHits(c, nullptr, xd_next);
  if (reset_port_ >= 0) xd_next[2 * width_] = c.input(reset_port_)[0];
}

void Pid::InitialStates(const BlockContext& c, double* x) const {
  const double* xi0 = c.parameter(initial_integrator_);
  const double* xf0 = c.parameter(initial_filter_);
  for (int i = 0; i < width_; ++i) {
    x[2 * i] = xi0[i];
    x[2 * i + 1] = xf0[i];
  }
}

void Pid::SetInitialState(const BlockContext& c, double* x0, double* xd0, AbstractState*) const {
  InitialStates(c, discrete_ ? xd0 : x0);
  if (discrete_ && reset_port_ >= 0) xd0[2 * width_] = 0.0;  // the reset signal before t = 0
}

void Pid::CalcZeroCrossings(const BlockContext& c, double* g) const {
  if (reset_port_ >= 0) g[0] = c.input(reset_port_)[0];
  if (!limited_) return;
  const double* x = c.continuous_state();
  const double* lo = c.parameter(lower_);
  const double* hi = c.parameter(upper_);
  for (int i = 0; i < width_; ++i) {
    const Channel sg = Signals(c, i, x[2 * i + 1]);
    const double v = sg.V(x[2 * i]);
    double* gi = g + limit_g_ + per_channel_ * i;
    // An infinite limit is never reached.
    gi[0] = std::isfinite(lo[i]) ? v - lo[i] : 1.0;
    gi[1] = std::isfinite(hi[i]) ? v - hi[i] : -1.0;
    if (per_channel_ == 3) gi[2] = sg.push;
  }
}

void Pid::ModesFromSignals(const BlockContext& c, const double* x, double* mode) const {
  const double* lo = c.parameter(lower_);
  const double* hi = c.parameter(upper_);
  for (int i = 0; i < width_; ++i) {
    const Channel sg = Signals(c, i, x[2 * i + 1]);
    const double v = sg.V(x[2 * i]);
    const double band = v > hi[i] ? 1.0 : v < lo[i] ? -1.0 : 0.0;
    mode[2 * i] = band;
    mode[2 * i + 1] = options_.anti_windup == AntiWindup::kClamping && band * sg.push > 0.0 ? 1.0 : 0.0;
  }
}

void Pid::UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const {
  if (reset_port_ >= 0 && crossed && crossed[0] != 0) {
    InitialStates(c, x);
    if (limited_) ModesFromSignals(c, x, mode);
    return;
  }
  if (!limited_) return;
  if (!crossed) return ModesFromSignals(c, x, mode);
  for (int i = 0; i < width_; ++i) {
    const int* ci = crossed + limit_g_ + per_channel_ * i;
    mode[2 * i] = BandMode(mode[2 * i], ci[0], ci[1]);
    if (per_channel_ < 3) continue;
    // The push's sign after the crossing: its direction when it crossed.
    const double push = ci[2] != 0 ? ci[2] : Signals(c, i, x[2 * i + 1]).push;
    mode[2 * i + 1] = mode[2 * i] * push > 0.0 ? 1.0 : 0.0;
  }
}

}  // namespace blockflow
