#include "blockflow/blocks/continuous/transfer_function.h"

#include <memory>
#include <stdexcept>
#include <vector>

#include "blockflow/blocks/kernels/transfer_function.h"
#include "blockflow/engine/block_code.h"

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
  DeclareRunConstants(1 + 2 * order_);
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

void TransferFunction::CalcRunConstants(const BlockContext& c, double* k) const {
  const double* num = c.parameter(num_);
  const double* den = c.parameter(den_);
  const double inv = 1.0 / den[0];
  k[0] = NumeratorTerm(num, inv, 0);
  for (int i = 1; i <= order_; ++i) {
    k[i] = NumeratorTerm(num, inv, i) - k[0] * den[i] * inv;
    k[order_ + i] = den[i] * inv;
  }
}

void TransferFunction::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::TransferFunctionOutput(order_, width_, num_offset_ == 0, c.run_constants(), c.input(0),
                                  c.continuous_state(), y);
}

void TransferFunction::CalcDerivatives(const BlockContext& c, double* xdot) const {
  if (order_ == 0) return;
  kernels::TransferFunctionDerivatives(order_, width_, c.run_constants(), c.input(0), c.continuous_state(), xdot);
}

namespace {

// The batched calls (engine/rhs_batch.h): item.k the run constants, a the
// order, b the width; kOrder and kWidth > 0 fix them at compile time.
template <bool kOut, bool kDer, bool kFeed, int kOrder, int kWidth>
void Batch(const RhsItem* items, int n, double, const double* x, double* xdot) noexcept {
  for (int i = 0; i < n; ++i) {
    const RhsItem& it = items[i];
    const int order = kOrder > 0 ? kOrder : it.a;
    const int width = kWidth > 0 ? kWidth : it.b;
    if constexpr (kOut) kernels::TransferFunctionOutput(order, width, kFeed, it.k, it.u, x + it.x, it.y);
    if constexpr (kDer) kernels::TransferFunctionDerivatives(order, width, it.k, it.u, x + it.x, xdot + it.x);
  }
}

template <bool kOut, bool kDer, bool kFeed>
RhsBatchFn Pick(bool lag) {
  return lag ? &Batch<kOut, kDer, kFeed, 1, 1> : &Batch<kOut, kDer, kFeed, 0, 0>;
}

}  // namespace

RhsBatch TransferFunction::RhsBatchFor(const BlockContext& c, const int*, int n, bool derivatives) const {
  const bool out = n > 0, der = derivatives && order_ > 0, feed = num_offset_ == 0;
  // A first-order lag per channel of one channel (the most common use)
  // has its own function, with the loops gone.
  const bool lag = order_ == 1 && width_ == 1;
  RhsBatchFn fn = nullptr;
  if (out && der) fn = feed ? Pick<true, true, true>(lag) : Pick<true, true, false>(lag);
  else if (out) fn = feed ? Pick<true, false, true>(lag) : Pick<true, false, false>(lag);
  else if (der) fn = Pick<false, true, false>(lag);
  else return {};
  return {fn, c.run_constants(), order_, width_};
}

bool TransferFunction::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/transfer_function.h");
  code.Statement("blockflow::kernels::TransferFunctionOutput(" + BlockCode::Int(order_) + ", " +
                 BlockCode::Int(width_) + ", " + BlockCode::Bool(num_offset_ == 0) + ", " + code.run_constants() +
                 ", " + code.input(0) + ", " + code.state() + ", " + code.output(0) + ")");
  return true;
}

bool TransferFunction::EmitDerivatives(BlockCode& code) const {
  if (order_ == 0) return true;
  code.UseKernel("blocks/kernels/transfer_function.h");
  code.Statement("blockflow::kernels::TransferFunctionDerivatives(" + BlockCode::Int(order_) + ", " +
                 BlockCode::Int(width_) + ", " + code.run_constants() + ", " + code.input(0) + ", " +
                 code.state() + ", " + code.derivative() + ")");
  return true;
}

}  // namespace blockflow
