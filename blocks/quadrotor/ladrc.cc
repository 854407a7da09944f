#include "blockflow/blocks/quadrotor/ladrc.h"

namespace blockflow {

namespace {

const ParamSpec kOmegaC{.name = "omega_c",
                        .type = ParamType::kChannels,
                        .unit = "rad/s",
                        .default_value = "6",
                        .constraint = Constraint::Positive(),
                        .doc = "controller bandwidth: both closed-loop poles at -omega_c"};

}  // namespace

Ladrc::Ladrc(std::string name, int width, std::vector<double> omega_c, std::vector<double> b,
             SampleTime sample_time)
    : AttitudeLaw(std::move(name), "ladrc", width, sample_time) {
  omega_c_ = DeclareGain(kOmegaC, std::move(omega_c));
  b_ = DeclareNominalGain(std::move(b));
  DeclareOutputPort("u", width, {kZ, kR});
}

BlockDescriptor Ladrc::Describe() {
  BlockDescriptor d;
  d.type = "ladrc";
  d.summary = "Linear ADRC: PD on the LESO's estimate, cancelling z3 (discrete)";
  d.equations =
      "u0 = omega_c^2 (r - z1) - 2 omega_c z2,  u = (u0 - z3) / b\n"
      "(rdot and rddot are accepted for swapping laws, and unused)";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kOmegaC,
      NominalGainParam(),
      AttitudeLawSampleTimeParam(),
  };
  d.inputs = AttitudeLawInputs();
  d.outputs = {{.name = "u", .width = "width", .doc = "torque"}};
  return d;
}

std::unique_ptr<Block> Ladrc::Make(const BlockArgs& args) {
  const SampleTime st = AttitudeLawSampleTime(args);
  return std::make_unique<Ladrc>(args.id(), args.width(), args.Channels(kOmegaC.name),
                                 args.Channels(NominalGainParam().name), st);
}

void Ladrc::CalcOutput(const BlockContext& c, int, double* y) const {
  const double* z = c.input(kZ);
  const double* r = c.input(kR);
  const double* omega_c = c.parameter(omega_c_);
  const double* b = c.parameter(b_);
  for (int i = 0; i < width(); ++i) {
    const double u0 = omega_c[i] * omega_c[i] * (r[i] - z[3 * i]) - 2.0 * omega_c[i] * z[3 * i + 1];
    y[i] = (u0 - z[3 * i + 2]) / b[i];
  }
}

}  // namespace blockflow
