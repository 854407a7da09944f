#include "super_twisting.h"

#include <cmath>

namespace blockflow_examples {

using namespace blockflow;

namespace {

// Each parameter is declared once: the descriptor lists it, the
// constructor declares it (docs/adding.md#adding-a-block).
const ParamSpec kK{.name = "k",
                   .type = ParamType::kChannels,
                   .unit = "1/s",
                   .default_value = "3",
                   .constraint = Constraint::Positive(),
                   .doc = "slope of the sliding surface s = k e + edot"};
const ParamSpec kK1{.name = "k1",
                    .type = ParamType::kChannels,
                    .default_value = "3",
                    .constraint = Constraint::NonNegative(),
                    .doc = "gain of the |s|^(1/2) term (in the units of sdot over |s|^(1/2))"};
const ParamSpec kK2{.name = "k2",
                    .type = ParamType::kChannels,
                    .default_value = "4",
                    .constraint = Constraint::NonNegative(),
                    .doc = "gain of the integral term v (in the units of sdot per second)"};

double Sign(double s) { return s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0); }
}  // namespace

SuperTwisting::SuperTwisting(std::string name, int width, std::vector<double> k,
                             std::vector<double> k1, std::vector<double> k2, std::vector<double> b,
                             SampleTime sample_time)
    : AttitudeLaw(std::move(name), "super_twisting", width, sample_time),
      period_(sample_time.period) {
  k_ = DeclareGain(kK, std::move(k));
  k1_ = DeclareGain(kK1, std::move(k1));
  k2_ = DeclareGain(kK2, std::move(k2));
  b_ = DeclareNominalGain(std::move(b));
  DeclareDiscreteState(width);  // v, from 0
  DeclareOutputPort("u", width, {kZ, kR, kRdot, kRddot});
  DeclareOutputPort("s", width, {kZ, kR, kRdot});
}

BlockDescriptor SuperTwisting::Describe() {
  BlockDescriptor d;
  d.type = "super_twisting";
  d.summary = "Super-twisting sliding-mode attitude law on an observer's estimate (discrete; a plugin)";
  d.equations =
      "e = z1 - r,  edot = z2 - rdot,  s = k e + edot\n"
      "u = (1/b) (-k1 |s|^(1/2) sign(s) + v - (k edot - rddot + z3))\n"
      "v[n+1] = v[n] - Ts k2 sign(s[n]),  v[0] = 0";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kK,
      kK1,
      kK2,
      NominalGainParam(),
      AttitudeLawSampleTimeParam(),
  };
  d.inputs = AttitudeLawInputs();
  d.outputs = SlidingLawOutputs();
  return d;
}

std::unique_ptr<Block> SuperTwisting::Make(const BlockArgs& args) {
  const SampleTime st = AttitudeLawSampleTime(args);
  return std::make_unique<SuperTwisting>(args.id(), args.width(), args.Channels(kK.name),
                                         args.Channels(kK1.name), args.Channels(kK2.name),
                                         args.Channels(NominalGainParam().name), st);
}

double SuperTwisting::Surface(const BlockContext& c, int i) const {
  const double* z = c.input(kZ);
  const double e = z[3 * i] - c.input(kR)[i];
  const double edot = z[3 * i + 1] - c.input(kRdot)[i];
  return c.parameter(k_)[i] * e + edot;
}

void SuperTwisting::CalcOutput(const BlockContext& c, int port, double* y) const {
  const double* z = c.input(kZ);
  const double* v = c.discrete_state();
  for (int i = 0; i < width(); ++i) {
    const double s = Surface(c, i);
    if (port == 1) {  // s
      y[i] = s;
      continue;
    }
    const double edot = z[3 * i + 1] - c.input(kRdot)[i];
    const double equivalent = c.parameter(k_)[i] * edot - c.input(kRddot)[i] + z[3 * i + 2];
    const double twisting = -c.parameter(k1_)[i] * std::sqrt(std::fabs(s)) * Sign(s) + v[i];
    y[i] = (twisting - equivalent) / c.parameter(b_)[i];
  }
}

void SuperTwisting::CalcDiscreteUpdate(const BlockContext& c, double* v_next,
                                       AbstractState*) const {
  const double* v = c.discrete_state();
  for (int i = 0; i < width(); ++i)
    v_next[i] = v[i] - period_ * c.parameter(k2_)[i] * Sign(Surface(c, i));
}

}  // namespace blockflow_examples
