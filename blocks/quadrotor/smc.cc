#include "blockflow/blocks/quadrotor/smc.h"

#include <cmath>

namespace blockflow {

namespace {

const ParamSpec kK{.name = "k",
                   .type = ParamType::kChannels,
                   .unit = "1/s",
                   .default_value = "3",
                   .constraint = Constraint::Positive(),
                   .doc = "slope of the sliding surface s = k e + edot"};
const ParamSpec kEta{.name = "eta",
                     .type = ParamType::kChannels,
                     .unit = "N*m",
                     .default_value = "0.5",
                     .constraint = Constraint::NonNegative(),
                     .doc = "switching gain"};
const ParamSpec kPhi{.name = "phi",
                     .type = ParamType::kChannels,
                     .unit = "rad/s",
                     .default_value = "0.1",
                     .constraint = Constraint::Positive(),
                     .doc = "boundary layer of sat: sat(s/phi)"};
const ParamSpec kSwitching{.name = "switching",
                           .type = ParamType::kChoice,
                           .default_value = "sign",
                           .choices = {"sign", "sat"},
                           .doc = "sign (the paper) or sat (boundary layer phi)"};

}  // namespace

Smc::Smc(std::string name, int width, std::vector<double> k, std::vector<double> eta,
         std::vector<double> b, Switching switching, std::vector<double> phi,
         SampleTime sample_time)
    : AttitudeLaw(std::move(name), "smc", width, sample_time), switching_(switching) {
  k_ = DeclareGain(kK, std::move(k));
  eta_ = DeclareGain(kEta, std::move(eta));
  b_ = DeclareNominalGain(std::move(b));
  phi_ = DeclareGain(kPhi, std::move(phi));
  DeclareOutputPort("u", width, {kZ, kR, kRdot, kRddot});
  DeclareOutputPort("s", width, {kZ, kR, kRdot});
}

BlockDescriptor Smc::Describe() {
  BlockDescriptor d;
  d.type = "smc";
  d.summary = "Sliding-mode attitude law on an observer's estimate (discrete)";
  d.equations =
      "e = z1 - r,  edot = z2 - rdot,  s = k e + edot\n"
      "u = -(1/b) (k edot - rddot + z3) - eta sign(s)   (sign(0) = 0;\n"
      "switching: sat uses clip(s/phi, -1, 1) instead of sign(s))";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kK,
      kEta,
      NominalGainParam(),
      kSwitching,
      kPhi,
      AttitudeLawSampleTimeParam(),
  };
  d.inputs = AttitudeLawInputs();
  d.outputs = SlidingLawOutputs();
  return d;
}

std::unique_ptr<Block> Smc::Make(const BlockArgs& args) {
  const SampleTime st = AttitudeLawSampleTime(args);
  const Switching switching =
      args.Choice(kSwitching.name) == "sat" ? Switching::kSat : Switching::kSign;
  return std::make_unique<Smc>(args.id(), args.width(), args.Channels(kK.name),
                               args.Channels(kEta.name), args.Channels(NominalGainParam().name),
                               switching, args.Channels(kPhi.name), st);
}

void Smc::CalcOutput(const BlockContext& c, int port, double* y) const {
  const double* z = c.input(kZ);
  const double* r = c.input(kR);
  const double* rdot = c.input(kRdot);
  const double* k = c.parameter(k_);
  for (int i = 0; i < width(); ++i) {
    const double e = z[3 * i] - r[i];
    const double edot = z[3 * i + 1] - rdot[i];
    const double s = k[i] * e + edot;
    if (port == 1) {  // s
      y[i] = s;
      continue;
    }
    const double rddot = c.input(kRddot)[i];
    const double z3 = z[3 * i + 2];
    // sign(s), or inside the boundary layer s / phi: that is clip(s / phi,
    // -1, 1), written so that an override phi = 0 falls back to sign(s).
    double switch_term = s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0);
    const double phi = c.parameter(phi_)[i];
    if (switching_ == Switching::kSat && std::fabs(s) < phi) switch_term = s / phi;
    y[i] = -(k[i] * edot - rddot + z3) / c.parameter(b_)[i] - c.parameter(eta_)[i] * switch_term;
  }
}

}  // namespace blockflow
