#include "blockflow/blocks/continuous/state_space.h"

#include <stdexcept>
#include <string>

#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace state_space {

namespace {
std::string Size(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}
}  // namespace

Matrices Checked(Eigen::MatrixXd a, Eigen::MatrixXd b, Eigen::MatrixXd c, Eigen::MatrixXd d,
                 std::vector<double> initial, const OnError& on_error) {
  auto fail = [&](const char* param, const std::string& message) {
    if (on_error) on_error(param, message);
    throw std::invalid_argument(std::string(param) + ": " + message);
  };
  const Eigen::Index n = a.rows();
  if (n < 1 || a.cols() != n) fail("A", "must be square with at least one row, got " + Size(a));
  if (b.rows() != n)
    fail("B", "is " + Size(b) + ": it needs one row per state (" + std::to_string(n) +
                  ", the size of A); write a column as [[b1], [b2], ...]");
  if (c.cols() != n)
    fail("C", "is " + Size(c) + ": it needs one column per state (" + std::to_string(n) +
                  ", the size of A)");
  if (d.size() == 0) d = Eigen::MatrixXd::Zero(c.rows(), b.cols());
  if (d.rows() != c.rows() || d.cols() != b.cols())
    fail("D", "is " + Size(d) + ", expected " + std::to_string(c.rows()) + " x " +
                  std::to_string(b.cols()) + " (rows of C x columns of B)");
  if (initial.empty()) initial.assign(n, 0.0);
  if (initial.size() == 1) initial.assign(n, initial[0]);
  if (initial.size() != static_cast<size_t>(n))
    fail("initial", "has " + std::to_string(initial.size()) + " values, expected 1 or " +
                        std::to_string(n) + " (one per state)");
  return {std::move(a), std::move(b), std::move(c), std::move(d), std::move(initial)};
}

Matrices FromArgs(const BlockArgs& args) {
  const Specs& p = ParamSpecs();
  Eigen::MatrixXd d = args.Has(p.d.name) ? args.Matrix(p.d.name) : Eigen::MatrixXd();
  return Checked(args.Matrix(p.a.name), args.Matrix(p.b.name), args.Matrix(p.c.name), std::move(d),
                 args.Vector(p.initial.name), [&](const char* param, const std::string& message) {
                   args.Fail(param, ErrorKind::kWidthMismatch, message);
                 });
}

std::vector<double> RowMajor(const Eigen::MatrixXd& m) {
  std::vector<double> out;
  out.reserve(m.size());
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) out.push_back(m(r, c));
  return out;
}

const Specs& ParamSpecs() {
  static const Specs specs{
      .a = {.name = "A",
            .type = ParamType::kMatrix,
            .required = true,
            .doc = "n x n state matrix (a list of rows)"},
      .b = {.name = "B",
            .type = ParamType::kMatrix,
            .required = true,
            .doc = "n x m input matrix"},
      .c = {.name = "C",
            .type = ParamType::kMatrix,
            .required = true,
            .doc = "p x n output matrix"},
      .d = {.name = "D", .type = ParamType::kMatrix, .doc = "p x m feedthrough (zero when absent)"},
      .initial = {.name = "initial",
                  .type = ParamType::kVector,
                  .unit = "any",
                  .default_value = "0",
                  .doc = "initial state (n values or 1)"},
  };
  return specs;
}

std::vector<ParamSpec> Params() {
  const Specs& p = ParamSpecs();
  return {p.a, p.b, p.c, p.d, p.initial};
}

}  // namespace state_space

StateSpace::StateSpace(std::string name, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                       const Eigen::MatrixXd& c, const Eigen::MatrixXd& d,
                       std::vector<double> initial)
    : Block(std::move(name), "state_space") {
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
  DeclareContinuousState(n_, initial_);
  DeclareSampleTime(SampleTime::Continuous());
}

BlockDescriptor StateSpace::Describe() {
  BlockDescriptor d;
  d.type = "state_space";
  d.summary = "Continuous linear system x' = A x + B u, y = C x + D u";
  d.equations = "x' = A x + B u,  y = C x + D u,  x(0) = initial";
  d.width_rule = WidthRule::kNone;
  d.params = state_space::Params();
  d.inputs = {{.name = "u", .width = "columns of B"}};
  d.outputs = {{.name = "y",
                .width = "rows of C",
                .doc = "feeds through from u only when D is nonzero"}};
  return d;
}

std::unique_ptr<Block> StateSpace::Make(const BlockArgs& args) {
  state_space::Matrices s = state_space::FromArgs(args);
  return std::make_unique<StateSpace>(args.id(), s.a, s.b, s.c, s.d, std::move(s.initial));
}

void StateSpace::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::StateSpaceOutput(n_, m_, p_, c.parameter(c_), d_ >= 0 ? c.parameter(d_) : nullptr,
                            c.continuous_state(), c.input(0), y);
}

void StateSpace::CalcDerivatives(const BlockContext& c, double* xdot) const {
  kernels::StateSpaceDerivatives(n_, m_, c.parameter(a_), c.parameter(b_), c.continuous_state(), c.input(0),
                                 xdot);
}

bool StateSpace::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/state_space.h");
  code.Statement("blockflow::kernels::StateSpaceOutput(" + BlockCode::Int(n_) + ", " + BlockCode::Int(m_) + ", " +
                 BlockCode::Int(p_) + ", " + code.parameter(c_) + ", " +
                 (d_ >= 0 ? code.parameter(d_) : std::string("nullptr")) + ", " + code.state() + ", " +
                 code.input(0) + ", " + code.output(0) + ")");
  return true;
}

bool StateSpace::EmitDerivatives(BlockCode& code) const {
  code.UseKernel("blocks/kernels/state_space.h");
  code.Statement("blockflow::kernels::StateSpaceDerivatives(" + BlockCode::Int(n_) + ", " + BlockCode::Int(m_) +
                 ", " + code.parameter(a_) + ", " + code.parameter(b_) + ", " + code.state() + ", " +
                 code.input(0) + ", " + code.derivative() + ")");
  return true;
}

}  // namespace blockflow
