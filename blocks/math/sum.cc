#include "blockflow/blocks/math/sum.h"

#include <stdexcept>

#include "blockflow/blocks/kernels/sum.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

Sum::Sum(std::string name, const std::string& signs, int width)
    : Block(std::move(name), "sum"), width_(width) {
  for (char s : signs) {
    if (s == '|' || s == ' ') continue;
    if (s != '+' && s != '-')
      throw std::invalid_argument("signs may hold only '+' and '-', got '" + signs + "'");
    signs_.push_back(s == '+' ? 1.0 : -1.0);
  }
  if (signs_.empty()) throw std::invalid_argument("signs must hold at least one '+' or '-'");
  std::vector<int> inputs;
  for (size_t i = 0; i < signs_.size(); ++i)
    inputs.push_back(DeclareInputPort("u" + std::to_string(i), width));
  DeclareOutputPort("y", width, inputs);
}

BlockDescriptor Sum::Describe() {
  BlockDescriptor d;
  d.type = "sum";
  d.summary = "Add and subtract signals";
  d.equations = "y = s0 u0 + s1 u1 + ...   (s_i from signs, e.g. \"+-\": y = u0 - u1)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {{.name = "signs",
               .type = ParamType::kString,
               .default_value = "++",
               .doc = "one '+' or '-' per input"}};
  d.inputs = {{.name = "u0, u1, ...", .width = "width", .doc = "one input per sign"}};
  d.outputs = {{.name = "y", .width = "width"}};
  return d;
}

std::unique_ptr<Block> Sum::Make(const BlockArgs& args) {
  return std::make_unique<Sum>(args.id(), args.String("signs"), args.width());
}

void Sum::CalcOutput(const BlockContext& c, int, double* y) const {
  if (signs_.empty()) return kernels::SumClear(width_, y);
  kernels::SumStart(width_, signs_[0], c.input(0), y);
  for (size_t k = 1; k < signs_.size(); ++k) kernels::SumAccumulate(width_, signs_[k], c.input(static_cast<int>(k)), y);
}

namespace {

// The batched output (engine/rhs_batch.h): item.k the signs, a the width,
// b the number of inputs; kWidth and kInputs > 0 fix them at compile time.
template <int kWidth, int kInputs>
void Batch(const RhsItem* items, int n, double, const double*, double*) noexcept {
  for (int i = 0; i < n; ++i) {
    const RhsItem& it = items[i];
    const int width = kWidth > 0 ? kWidth : it.a, inputs = kInputs > 0 ? kInputs : it.b;
    kernels::SumStart(width, it.k[0], it.in[0], it.y);
    for (int k = 1; k < inputs; ++k) kernels::SumAccumulate(width, it.k[k], it.in[k], it.y);
  }
}

}  // namespace

RhsBatch Sum::RhsBatchFor(const BlockContext&, const int*, int n, bool) const {
  if (n == 0) return {};
  const int inputs = static_cast<int>(signs_.size());
  // One channel, two inputs (an error, a feedback junction) has its own
  // function, with the loops gone.
  return {width_ == 1 && inputs == 2 ? &Batch<1, 2> : &Batch<0, 0>, signs_.data(), width_, inputs};
}

bool Sum::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/sum.h");
  const std::string width = BlockCode::Int(width_);
  if (signs_.empty()) code.Statement("blockflow::kernels::SumClear(" + width + ", " + code.output(0) + ")");
  for (size_t k = 0; k < signs_.size(); ++k)
    code.Statement(std::string("blockflow::kernels::") + (k == 0 ? "SumStart(" : "SumAccumulate(") + width + ", " +
                   BlockCode::Real(signs_[k]) + ", " + code.input(static_cast<int>(k)) + ", " + code.output(0) + ")");
  return true;
}

}  // namespace blockflow
