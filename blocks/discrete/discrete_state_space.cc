#include "blockflow/blocks/discrete/discrete_state_space.h"

#include "blockflow/blocks/continuous/state_space.h"

namespace blockflow {

DiscreteStateSpace::DiscreteStateSpace(std::string name, const Eigen::MatrixXd& a,
                                       const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                                       const Eigen::MatrixXd& d, std::vector<double> initial,
                                       SampleTime sample_time)
    : Block(std::move(name), "discrete_state_space") {
  state_space::Matrices s = state_space::Checked(a, b, c, d, std::move(initial));
  n_ = static_cast<int>(s.a.rows());
  m_ = static_cast<int>(s.b.cols());
  p_ = static_cast<int>(s.c.rows());
  const state_space::Specs& spec = state_space::ParamSpecs();
  a_ = DeclareParameter(spec.a, state_space::RowMajor(s.a));
  b_ = DeclareParameter(spec.b, state_space::RowMajor(s.b));
  c_ = DeclareParameter(spec.c, state_space::RowMajor(s.c));
  const bool feedthrough = !s.d.isZero(0.0);
  if (feedthrough) d_ = DeclareParameter(spec.d, state_space::RowMajor(s.d));
  initial_ = DeclareParameter(spec.initial, std::move(s.initial));
  const int u = DeclareInputPort("u", m_);
  DeclareOutputPort("y", p_, feedthrough ? std::vector<int>{u} : std::vector<int>{});
  DeclareDiscreteState(n_, initial_);
  DeclareSampleTime(sample_time);
}

BlockDescriptor DiscreteStateSpace::Describe() {
  BlockDescriptor d;
  d.type = "discrete_state_space";
  d.summary = "Discrete linear system x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k]";
  d.equations = "x[k+1] = A x[k] + B u[k],  y[k] = C x[k] + D u[k],  x[0] = initial";
  d.width_rule = WidthRule::kNone;
  d.params = state_space::Params();
  ParamSpec st = SampleTimeParam("", "the period in s, or [period, offset]");
  st.required = true;
  d.params.push_back(st);
  d.inputs = {{.name = "u", .width = "columns of B"}};
  d.outputs = {{.name = "y",
                .width = "rows of C",
                .doc = "feeds through from u only when D is nonzero"}};
  return d;
}

std::unique_ptr<Block> DiscreteStateSpace::Make(const BlockArgs& args) {
  SampleTime st = args.sample_time();
  if (!st.is_discrete())
    args.Fail("sample_time", ErrorKind::kSampleTime,
              "a discrete_state_space needs a sample period > 0");
  state_space::Matrices s = state_space::FromArgs(args);
  return std::make_unique<DiscreteStateSpace>(args.id(), s.a, s.b, s.c, s.d,
                                              std::move(s.initial), st);
}

void DiscreteStateSpace::CalcOutput(const BlockContext& c, int, double* y) const {
  state_space::MultiplyRowMajor(c.parameter(c_), p_, n_, c.discrete_state(), y, false);
  if (d_ >= 0) state_space::MultiplyRowMajor(c.parameter(d_), p_, m_, c.input(0), y, true);
}

void DiscreteStateSpace::CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                                            AbstractState*) const {
  state_space::MultiplyRowMajor(c.parameter(a_), n_, n_, c.discrete_state(), xd_next, false);
  state_space::MultiplyRowMajor(c.parameter(b_), n_, m_, c.input(0), xd_next, true);
}

}  // namespace blockflow
