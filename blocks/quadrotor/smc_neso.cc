#include "blockflow/blocks/quadrotor/smc_neso.h"

namespace blockflow {

SmcNeso::SmcNeso(std::string name, int width, std::vector<double> c, std::vector<double> kk,
                 std::vector<double> b, SampleTime sample_time)
    : AttitudeLaw(std::move(name), "smc_neso", width, sample_time) {
  c_ = DeclareParameter("c", PerChannel(std::move(c), "c", Constraint::Positive()));
  kk_ = DeclareParameter("kk", PerChannel(std::move(kk), "kk", Constraint::Positive()));
  b_ = DeclareParameter("b", NominalGain(std::move(b)));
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
      {"c", ParamType::kChannels, "1/s", "3", false, Constraint::Positive(), {},
       "slope of the sliding surface s = c Theta + Thetadot"},
      {"kk", ParamType::kChannels, "1/s", "3", false, Constraint::Positive(), {},
       "decay rate of s"},
      NominalGainParam(),
      AttitudeLawSampleTimeParam(),
  };
  d.inputs = AttitudeLawInputs();
  d.outputs = SlidingLawOutputs();
  return d;
}

std::unique_ptr<Block> SmcNeso::Make(const BlockArgs& args) {
  const SampleTime st = AttitudeLawSampleTime(args);
  return std::make_unique<SmcNeso>(args.id(), args.width(), args.Channels("c"),
                                   args.Channels("kk"), AttitudeLawNominalGain(args),
                                   st);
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
