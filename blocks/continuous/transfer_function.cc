#include "blockflow/blocks/continuous/transfer_function.h"

#include <memory>
#include <stdexcept>
#include <vector>

namespace blockflow {

namespace {

const ParamSpec kNum{.name = "num",
                     .type = ParamType::kVector,
                     .default_value = "1",
                     .doc = "numerator, highest power first"};
const ParamSpec kDen{.name = "den",
                     .type = ParamType::kVector,
                     .required = true,
                     .doc = "denominator, highest power first; den[0] != 0"};

// The realisation's coefficients of one context (the header's b_0,
// b_k - b_0 a_k and a_k for k = 1..n), from its num and den.
struct Coefficients final : AbstractState {
  double b0 = 0.0;
  std::vector<double> output;  // [k]: b_k - b_0 a_k, k = 1..n (index 0 unused)
  std::vector<double> a;       // [k]: den[k] / den[0] as den[k] * (1 / den[0])
  std::unique_ptr<AbstractState> Clone() const override { return std::make_unique<Coefficients>(*this); }
};

}  // namespace

TransferFunction::TransferFunction(std::string name, std::vector<double> num,
                                   std::vector<double> den, int width)
    : Block(std::move(name), "transfer_function"), width_(width) {
  if (den.empty() || den[0] == 0.0)
    FailParameter(kDen, ErrorKind::kOutOfRange, "den[0] (the highest power) must be nonzero");
  while (num.size() > 1 && num[0] == 0.0) num.erase(num.begin());
  if (num.empty()) num = {0.0};
  if (num.size() > den.size())
    FailParameter(kNum, ErrorKind::kOutOfRange,
                  "the transfer function is improper: num has degree " +
                      std::to_string(num.size() - 1) + ", above den's " +
                      std::to_string(den.size() - 1) + "; only proper ones can be realised");
  order_ = static_cast<int>(den.size()) - 1;
  num_offset_ = static_cast<int>(den.size() - num.size());
  num_ = DeclareParameter(kNum, std::move(num));
  den_ = DeclareParameter(kDen, std::move(den));
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, num_offset_ == 0 ? std::vector<int>{u} : std::vector<int>{});
  DeclareContinuousState(order_ * width);
  DeclareSampleTime(SampleTime::Continuous());
}

BlockDescriptor TransferFunction::Describe() {
  BlockDescriptor d;
  d.type = "transfer_function";
  d.summary = "Continuous transfer function num(s)/den(s), one copy per channel";
  d.equations =
      "Y(s)/U(s) = (num[0] s^m + ... + num[m]) / (den[0] s^n + ... + den[n]),  m <= n";
  d.width_rule = WidthRule::kFromInput;
  d.params = {
      kNum,
      kDen,
  };
  d.inputs = {{.name = "u", .width = "width"}};
  d.outputs = {{.name = "y",
                .width = "width",
                .doc = "feeds through from u only when deg num = deg den"}};
  return d;
}

std::unique_ptr<Block> TransferFunction::Make(const BlockArgs& args) {
  return std::make_unique<TransferFunction>(args.id(), args.Vector(kNum.name),
                                            args.Vector(kDen.name), args.width());
}

double TransferFunction::NumeratorTerm(const double* num, double inv_den0, int k) const {
  return k >= num_offset_ ? num[k - num_offset_] * inv_den0 : 0.0;
}

std::unique_ptr<AbstractState> TransferFunction::AllocateAbstractState() const {
  auto k = std::make_unique<Coefficients>();
  k->output.assign(order_ + 1, 0.0);
  k->a.assign(order_ + 1, 0.0);
  return k;
}

void TransferFunction::SetInitialState(const BlockContext& c, double* x0, double* xd0,
                                       AbstractState* abstract) const {
  Block::SetInitialState(c, x0, xd0, abstract);
  // The same expressions, in the same order, as an evaluation would use, so
  // that the run is what it was when they were computed at every call.
  auto& k = *static_cast<Coefficients*>(abstract);
  const double* num = c.parameter(num_);
  const double* den = c.parameter(den_);
  const double inv = 1.0 / den[0];
  k.b0 = NumeratorTerm(num, inv, 0);
  for (int i = 1; i <= order_; ++i) {
    k.output[i] = NumeratorTerm(num, inv, i) - k.b0 * den[i] * inv;
    k.a[i] = den[i] * inv;
  }
}

void TransferFunction::CalcOutput(const BlockContext& c, int, double* y) const {
  const auto& k = *static_cast<const Coefficients*>(c.abstract_state());
  const double* u = c.input(0);
  const double* out = k.output.data();
  for (int ch = 0; ch < width_; ++ch) {
    const double* x = c.continuous_state() + ch * order_;
    double acc = num_offset_ == 0 ? k.b0 * u[ch] : 0.0;
    for (int i = 1; i <= order_; ++i) acc += out[i] * x[order_ - i];
    y[ch] = acc;
  }
}

void TransferFunction::CalcDerivatives(const BlockContext& c, double* xdot) const {
  if (order_ == 0) return;
  const auto& k = *static_cast<const Coefficients*>(c.abstract_state());
  const double* a = k.a.data();
  const double* u = c.input(0);
  for (int ch = 0; ch < width_; ++ch) {
    const double* x = c.continuous_state() + ch * order_;
    double* dx = xdot + ch * order_;
    for (int i = 0; i + 1 < order_; ++i) dx[i] = x[i + 1];
    double top = u[ch];
    for (int i = 1; i <= order_; ++i) top -= a[i] * x[order_ - i];
    dx[order_ - 1] = top;
  }
}

}  // namespace blockflow
