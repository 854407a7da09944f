#include "blockflow/blocks/quadrotor/ladrc.h"

namespace blockflow {

namespace {

const ParamSpec kOmegaC{.name = "omega_c",
                        .type = ParamType::kChannels,
                        .unit = "rad/s",
                        .default_value = "6",
                        .constraint = Constraint::Positive(),
                        .doc = "controller bandwidth: both closed-loop poles at -omega_c"};
const ParamSpec kFeedforward{.name = "feedforward",
                             .type = ParamType::kChoice,
                             .default_value = "none",
                             .choices = {"none", "reference"},
                             .doc = "none (the paper) or reference: add 2 omega_c rdot + rddot to u0"};

}  // namespace

Ladrc::Ladrc(std::string name, int width, std::vector<double> omega_c, std::vector<double> b,
             SampleTime sample_time, Feedforward feedforward)
    : AttitudeLaw(std::move(name), "ladrc", width, sample_time), feedforward_(feedforward) {
  omega_c_ = DeclareGain(kOmegaC, std::move(omega_c));
  b_ = DeclareNominalGain(std::move(b));
  if (feedforward_ == Feedforward::kReference)
    DeclareOutputPort("u", width, {kZ, kR, kRdot, kRddot});
  else
    DeclareOutputPort("u", width, {kZ, kR});
}

BlockDescriptor Ladrc::Describe() {
  BlockDescriptor d;
  d.type = "ladrc";
  d.summary = "Linear ADRC: PD on the LESO's estimate, cancelling z3 (discrete)";
  d.equations =
      "u0 = omega_c^2 (r - z1) - 2 omega_c z2,  u = (u0 - z3) / b\n"
      "(rdot and rddot are accepted for swapping laws, and unused; with\n"
      "feedforward: reference, u0 = omega_c^2 (r - z1) + 2 omega_c (rdot - z2) + rddot)";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kOmegaC,
      NominalGainParam(),
      kFeedforward,
      AttitudeLawSampleTimeParam(),
  };
  d.inputs = AttitudeLawInputs();
  d.outputs = {{.name = "u", .width = "width", .doc = "torque"}};
  return d;
}

std::unique_ptr<Block> Ladrc::Make(const BlockArgs& args) {
  const SampleTime st = AttitudeLawSampleTime(args);
  const Feedforward feedforward =
      args.Choice(kFeedforward.name) == "reference" ? Feedforward::kReference : Feedforward::kNone;
  return std::make_unique<Ladrc>(args.id(), args.width(), args.Channels(kOmegaC.name),
                                 args.Channels(NominalGainParam().name), st, feedforward);
}

void Ladrc::CalcOutput(const BlockContext& c, int, double* y) const {
  const double* z = c.input(kZ);
  const double* r = c.input(kR);
  const double* omega_c = c.parameter(omega_c_);
  const double* b = c.parameter(b_);
  const bool feedforward = feedforward_ == Feedforward::kReference;
  const double* rdot = feedforward ? c.input(kRdot) : nullptr;
  const double* rddot = feedforward ? c.input(kRddot) : nullptr;
  for (int i = 0; i < width(); ++i) {
    double u0 = omega_c[i] * omega_c[i] * (r[i] - z[3 * i]) - 2.0 * omega_c[i] * z[3 * i + 1];
    if (feedforward) u0 += 2.0 * omega_c[i] * rdot[i] + rddot[i];
    y[i] = (u0 - z[3 * i + 2]) / b[i];
  }
}

}  // namespace blockflow
