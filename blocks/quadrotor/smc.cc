#include "blockflow/blocks/quadrotor/smc.h"

#include <cmath>

namespace blockflow {

Smc::Smc(std::string name, int width, std::vector<double> k, std::vector<double> eta,
         std::vector<double> b, Switching switching, std::vector<double> phi,
         SampleTime sample_time)
    : AttitudeLaw(std::move(name), "smc", width, sample_time), switching_(switching) {
  k_ = DeclareParameter("k", PerChannel(std::move(k), "k", Constraint::Positive()));
  eta_ = DeclareParameter("eta", PerChannel(std::move(eta), "eta", Constraint::NonNegative()));
  b_ = DeclareParameter("b", NominalGain(std::move(b)));
  phi_ = DeclareParameter("phi", PerChannel(std::move(phi), "phi", Constraint::Positive()));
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
      {"k", ParamType::kChannels, "1/s", "3", false, Constraint::Positive(), {},
       "slope of the sliding surface s = k e + edot"},
      {"eta", ParamType::kChannels, "N*m", "0.5", false, Constraint::NonNegative(), {},
       "switching gain"},
      NominalGainParam(),
      {"switching", ParamType::kChoice, "", "sign", false, {}, {"sign", "sat"},
       "sign (the paper) or sat (boundary layer phi)"},
      {"phi", ParamType::kChannels, "rad/s", "0.1", false, Constraint::Positive(), {},
       "boundary layer of sat: sat(s/phi)"},
      AttitudeLawSampleTimeParam(),
  };
  d.inputs = AttitudeLawInputs();
  d.outputs = SlidingLawOutputs();
  return d;
}

std::unique_ptr<Block> Smc::Make(const BlockArgs& args) {
  const SampleTime st = AttitudeLawSampleTime(args);
  const Switching switching =
      args.Choice("switching") == "sat" ? Switching::kSat : Switching::kSign;
  return std::make_unique<Smc>(args.id(), args.width(), args.Channels("k"), args.Channels("eta"),
                               AttitudeLawNominalGain(args), switching, args.Channels("phi"),
                               st);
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
