#include "blockflow/blocks/quadrotor/leso.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "blockflow/blocks/kernels/leso.h"
#include "blockflow/blocks/quadrotor/leso_discrete.h"
#include "blockflow/blocks/quadrotor/shared_params.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec& kInitial = quadrotor_params::kObserverInitial;

const ParamSpec kOmegaO{.name = "omega_o",
                        .type = ParamType::kChannels,
                        .unit = "rad/s",
                        .required = true,
                        .constraint = Constraint::Positive(),
                        .doc = "observer bandwidth: every error pole at -omega_o "
                               "(discrete: exp(-omega_o T))"};
const ParamSpec kNominalGain{.name = "b",
                             .type = ParamType::kChannels,
                             .required = true,
                             .doc = "nominal input gain (1/I)"};
const ParamSpec kMode{.name = "mode",
                      .type = ParamType::kChoice,
                      .default_value = "continuous",
                      .choices = {"continuous", "discrete"},
                      .doc = "continuous (integrated by the solver) or discrete (current "
                             "estimator)"};

}  // namespace

Leso::Leso(std::string name, std::vector<double> omega_o, std::vector<double> b,
           std::vector<double> initial, int width, SampleTime sample_time)
    : Block(std::move(name), "leso"), width_(width), discrete_(sample_time.is_discrete()) {
  if (width < 1) throw std::invalid_argument("a leso needs width >= 1");
  if (!sample_time.is_continuous() && !sample_time.is_discrete())
    FailParameter("sample_time", ErrorKind::kSampleTime,
                  "a leso is continuous or discrete with a period, not " + sample_time.ToString());
  if (discrete_ && !(sample_time.period > 0.0 && std::isfinite(sample_time.period)))
    FailParameter("sample_time", ErrorKind::kSampleTime,
                  "a discrete leso needs a sample period > 0");
  period_ = sample_time.period;
  omega_o_ = DeclareParameter(kOmegaO, std::move(omega_o), width);
  b_ = DeclareParameter(kNominalGain, std::move(b), width);
  initial_ = DeclareParameter(kInitial, std::move(initial), 3 * width, "3*width");
  const int y = DeclareInputPort("y", width);
  DeclareInputPort("u", width);
  // Continuous: z is the state. Discrete: z[k] reads y[k], and u only
  // through the discrete state (u[k-1]).
  DeclareOutputPort("z", 3 * width, discrete_ ? std::vector<int>{y} : std::vector<int>{});
  if (discrete_) DeclareDiscreteState(4 * width);
  else DeclareContinuousState(3 * width, initial_);
  DeclareSampleTime(sample_time);
}

BlockDescriptor Leso::Describe() {
  BlockDescriptor d;
  d.type = "leso";
  d.summary = "Linear extended state observer (angle, rate, lumped disturbance per channel)";
  d.equations =
      "continuous: z1' = z2 + 3 w (y - z1),  z2' = z3 + 3 w^2 (y - z1) + b u,  "
      "z3' = w^3 (y - z1)   (w = omega_o)\n"
      "discrete (current estimator, period T): zbar = Phi z[k-1] + Gamma u[k-1],  "
      "z[k] = zbar + Lc (y[k] - zbar_1),\n"
      "  Phi = [[1, T, T^2/2], [0, 1, T], [0, 0, 1]],  Gamma = [b T^2/2, b T, 0],\n"
      "  Lc = [1 - beta^3, 3 (1 - beta)^2 (1 + beta) / (2 T), (1 - beta)^3 / T^2],  "
      "beta = exp(-w T)";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kOmegaO,
      kNominalGain,
      kInitial,
      kMode,
      SampleTimeParam("", "mode discrete only: the period in s, or [period, offset]; "
                          "default 0.02"),
  };
  d.inputs = {{.name = "y", .width = "width", .doc = "measured output"},
              {.name = "u", .width = "width", .doc = "control applied"}};
  d.outputs = {{.name = "z",
                .width = "3*width",
                .doc = "[z1, z2, z3] per channel; continuous: no feedthrough; discrete: from y "
                       "only"}};
  return d;
}

std::unique_ptr<Block> Leso::Make(const BlockArgs& args) {
  SampleTime st = SampleTime::Continuous();
  if (args.Choice(kMode.name) == "discrete") {
    st = args.Has("sample_time") ? args.sample_time() : SampleTime::Discrete(0.02);
    if (!st.is_discrete())
      args.Fail("sample_time", ErrorKind::kSampleTime,
                "a discrete leso needs a sample period > 0, not '" + st.ToString() + "'");
  } else if (args.Has("sample_time") && !args.sample_time().is_continuous()) {
    args.Fail("sample_time", ErrorKind::kSampleTime,
              "applies only to mode: discrete (this leso is continuous)");
  }
  return std::make_unique<Leso>(args.id(), args.Channels(kOmegaO.name),
                                args.Channels(kNominalGain.name), args.Vector(kInitial.name),
                                args.width(), st);
}

void Leso::CalcOutput(const BlockContext& c, int, double* z) const {
  if (discrete_) return CalcCurrentEstimate(c, z);
  kernels::LesoEstimate(width_, c.continuous_state(), z);
}

void Leso::CalcDerivatives(const BlockContext& c, double* zdot) const {
  if (discrete_) return;
  kernels::LesoDerivatives(width_, c.parameter(omega_o_), c.parameter(b_), c.input(0), c.input(1),
                           c.continuous_state(), zdot);
}

bool Leso::EmitOutput(BlockCode& code, int) const {
  if (discrete_) return false;
  code.UseKernel("blocks/kernels/leso.h");
  code.Statement("blockflow::kernels::LesoEstimate(" + BlockCode::Int(width_) + ", " + code.state() +
                 ", " + code.output(0) + ")");
  return true;
}

bool Leso::EmitDerivatives(BlockCode& code) const {
  if (discrete_) return true;  // no continuous state: nothing to compute
  code.UseKernel("blocks/kernels/leso.h");
  code.Statement("blockflow::kernels::LesoDerivatives(" + BlockCode::Int(width_) + ", " +
                 code.parameter(omega_o_) + ", " + code.parameter(b_) + ", " + code.input(0) + ", " +
                 code.input(1) + ", " + code.state() + ", " + code.derivative() + ")");
  return true;
}

void Leso::CalcDiscreteUpdate(const BlockContext& c, double* xd_next, AbstractState*) const {
  if (!discrete_) return;
  CalcCurrentEstimate(c, xd_next);
  std::copy(c.input(1), c.input(1) + width_, xd_next + 3 * width_);
}

void Leso::SetInitialState(const BlockContext& c, double* x0, double* xd0,
                           AbstractState* abstract) const {
  if (!discrete_) return Block::SetInitialState(c, x0, xd0, abstract);
  const double* z0 = c.parameter(initial_);
  std::copy(z0, z0 + 3 * width_, xd0);
  std::fill(xd0 + 3 * width_, xd0 + 4 * width_, 0.0);  // u[-1] = 0
}

void Leso::CalcCurrentEstimate(const BlockContext& c, double* z) const {
  const double* z_prev = c.discrete_state();
  const double* u_prev = z_prev + 3 * width_;
  const double* y = c.input(0);
  const double* omega_o = c.parameter(omega_o_);
  const double* b = c.parameter(b_);
  for (int i = 0; i < width_; ++i)
    leso_discrete::CurrentEstimate(z_prev + 3 * i, u_prev[i], y[i], omega_o[i], b[i], period_,
                                   z + 3 * i);
}

}  // namespace blockflow
