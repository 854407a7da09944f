#include "blockflow/blocks/math/gain.h"

#include "blockflow/blocks/kernels/gain.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

namespace {

const ParamSpec kGain{.name = "k",
                      .type = ParamType::kMatrix,
                      .unit = "any",
                      .default_value = "1",
                      .doc = "the gain"};

}  // namespace

Gain::Gain(std::string name, std::vector<double> k, int width)
    : Block(std::move(name), "gain"), matrix_(false), rows_(width), cols_(width) {
  k_ = DeclareParameter(kGain, std::move(k), width);
  int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", width, {u});
}

Gain::Gain(std::string name, const Eigen::MatrixXd& k)
    : Block(std::move(name), "gain"), matrix_(true),
      rows_(static_cast<int>(k.rows())), cols_(static_cast<int>(k.cols())) {
  std::vector<double> row_major;
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) row_major.push_back(k(r, c));
  k_ = DeclareParameter(kGain, std::move(row_major));
  int u = DeclareInputPort("u", cols_);
  DeclareOutputPort("y", rows_, {u});
}

BlockDescriptor Gain::Describe() {
  BlockDescriptor d;
  d.type = "gain";
  d.summary = "Multiply by a scalar, per-channel or matrix gain";
  d.equations = "y = k u   (elementwise; or the matrix product when k is a list of rows)";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kGain};
  d.inputs = {{.name = "u", .width = "width (columns of k)"}};
  d.outputs = {{.name = "y", .width = "width (rows of k)"}};
  return d;
}

std::unique_ptr<Block> Gain::Make(const BlockArgs& args) {
  const ParamValue& k = args.Get(kGain.name);
  if (k.shape == ParamValue::Shape::kMatrix)
    return std::make_unique<Gain>(args.id(), args.Matrix(kGain.name));
  return std::make_unique<Gain>(args.id(), args.Channels(kGain.name), args.width());
}

void Gain::CalcOutput(const BlockContext& c, int, double* y) const {
  kernels::GainOutput(matrix_, rows_, cols_, c.parameter(k_), c.input(0), y);
}

namespace {

// The batched output (engine/rhs_batch.h): item.k the gain, a the rows, b
// the columns; kRows > 0 fixes the rows of an element-wise gain.
template <bool kMatrix, int kRows>
void Batch(const RhsItem* items, int n, double, const double*, double*) noexcept {
  for (int i = 0; i < n; ++i) {
    const RhsItem& it = items[i];
    kernels::GainOutput(kMatrix, kRows > 0 ? kRows : it.a, it.b, it.k, it.u, it.y);
  }
}

}  // namespace

RhsBatch Gain::RhsBatchFor(const BlockContext& c, const int*, int n, bool) const {
  if (n == 0) return {};
  const RhsBatchFn fn = matrix_ ? &Batch<true, 0> : rows_ == 1 ? &Batch<false, 1> : &Batch<false, 0>;
  return {fn, c.parameter(k_), rows_, cols_};
}

bool Gain::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/gain.h");
  code.Statement("blockflow::kernels::GainOutput(" + BlockCode::Bool(matrix_) + ", " + BlockCode::Int(rows_) + ", " +
                 BlockCode::Int(cols_) + ", " + code.parameter(k_) + ", " + code.input(0) + ", " + code.output(0) +
                 ")");
  return true;
}

}  // namespace blockflow
