#include "blockflow/blocks/quadrotor/smc_neso.h"

namespace blockflow {

namespace {

const ParamSpec kC{.name = "c",
                   .type = ParamType::kChannels,
                   .unit = "1/s",
                   .default_value = "3",
                   .constraint = Constraint::Positive(),
                   .doc = "slope of the sliding surface s = c Theta + Thetadot"};
const ParamSpec kKk{.name = "kk",
                    .type = ParamType::kChannels,
                    .unit = "1/s",
                    .default_value = "3",
                    .constraint = Constraint::Positive(),
                    .doc = "decay rate of s"};

}  // namespace

SmcNeso::SmcNeso(std::string name, int width, std::vector<double> c, std::vector<double> kk,
                 std::vector<double> b, SampleTime sample_time)
    : AttitudeLaw(std::move(name), "smc_neso", width, sample_time) {
  c_ = DeclareGain(kC, std::move(c));
  kk_ = DeclareGain(kKk, std::move(kk));
  b_ = DeclareNominalGain(std::move(b));
  DeclareOutputPort("u", width, {kZ, kR, kRdot, kRddot});
  DeclareOutputPort("s", width, {kZ, kR, kRdot});
}

BlockDescriptor SmcNeso::Describe() {
  BlockDescriptor d;
  d.type = "smc_neso";
  d.summary = "Sliding-mode law of the SMC-NESO comparison (discrete)";
  d.equations =
      "Theta = z1 - r,  Thetadot = z2 - rdot,  s = c Theta + Thetadot\n"
      "u = (1/b) (-kk s - c Thetadot + rddot - z3)";
  d.width_rule = WidthRule::kChannels;
  d.params = {
      kC,
      kKk,
      NominalGainParam(),
      AttitudeLawSampleTimeParam(),
  };
  d.inputs = AttitudeLawInputs();
  d.outputs = SlidingLawOutputs();
  return d;
}

std::unique_ptr<Block> SmcNeso::Make(const BlockArgs& args) {
  const SampleTime st = AttitudeLawSampleTime(args);
  return std::make_unique<SmcNeso>(args.id(), args.width(), args.Channels(kC.name),
                                   args.Channels(kKk.name),
                                   args.Channels(NominalGainParam().name), st);
}

void SmcNeso::CalcOutput(const BlockContext& ctx, int port, double* y) const {
  const double* z = ctx.input(kZ);
  const double* r = ctx.input(kR);
  const double* rdot = ctx.input(kRdot);
  const double* c = ctx.parameter(c_);
  for (int i = 0; i < width(); ++i) {
    const double theta = z[3 * i] - r[i];
    const double theta_dot = z[3 * i + 1] - rdot[i];
    const double s = c[i] * theta + theta_dot;
    if (port == 1) {  // s
      y[i] = s;
      continue;
    }
    const double rddot = ctx.input(kRddot)[i];
    y[i] = (-ctx.parameter(kk_)[i] * s - c[i] * theta_dot + rddot - z[3 * i + 2]) /
           ctx.parameter(b_)[i];
  }
}

}  // namespace blockflow
