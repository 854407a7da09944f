#include "blockflow/engine/block_harness.h"

#include <stdexcept>

#include "blockflow/engine/diagram_builder.h"

namespace blockflow {

namespace {
// A source whose output the harness writes directly.
class FixedInput final : public Block {
 public:
  FixedInput(std::string name, int width) : Block(std::move(name), "fixed_input") {
    DeclareOutputPort("y", width, {});
    DeclareSampleTime(SampleTime::Constant());
  }
  void CalcOutput(const BlockContext&, int, double*) const override {}
};
}  // namespace

BlockHarness::BlockHarness(std::unique_ptr<Block> block) {
  DiagramBuilder builder;
  Block* b = builder.AddBlock(std::move(block));
  const std::string name = b->name();
  for (int i = 0; i < b->num_inputs(); ++i) {
    const std::string src = "__input" + std::to_string(i);
    builder.AddBlock(std::make_unique<FixedInput>(src, b->input(i).width));
    builder.Connect(src, "y", name, b->input(i).name);
  }
  diagram_ = builder.Build();
  index_ = diagram_->FindBlock(name);
  context_ = diagram_->CreateContext();
}

void BlockHarness::SetInput(const std::string& port, const std::vector<double>& value) {
  int p = block().FindInput(port);
  if (p < 0) throw std::invalid_argument("no input '" + port + "'");
  SetInput(p, value);
}

void BlockHarness::SetInput(int port, const std::vector<double>& value) {
  if (static_cast<int>(value.size()) != block().input(port).width)
    throw std::invalid_argument("input '" + block().input(port).name + "' has width " +
                                std::to_string(block().input(port).width));
  PortRef src = diagram_->Driver(index_, port);
  std::copy(value.begin(), value.end(), context_->mutable_output(src));
}

void BlockHarness::SetContinuousState(const std::vector<double>& x) {
  const BlockLayout& l = diagram_->layout(index_);
  if (static_cast<int>(x.size()) != l.x_size) throw std::invalid_argument("wrong state size");
  std::copy(x.begin(), x.end(), context_->continuous_state().begin() + l.x_offset);
}

void BlockHarness::SetDiscreteState(const std::vector<double>& xd) {
  const BlockLayout& l = diagram_->layout(index_);
  if (static_cast<int>(xd.size()) != l.xd_size) throw std::invalid_argument("wrong state size");
  std::copy(xd.begin(), xd.end(), context_->discrete_state().begin() + l.xd_offset);
}

std::vector<double> BlockHarness::ContinuousState() const {
  const BlockLayout& l = diagram_->layout(index_);
  auto b = context_->continuous_state().begin() + l.x_offset;
  return {b, b + l.x_size};
}

std::vector<double> BlockHarness::DiscreteState() const {
  const BlockLayout& l = diagram_->layout(index_);
  auto b = context_->discrete_state().begin() + l.xd_offset;
  return {b, b + l.xd_size};
}

std::vector<double> BlockHarness::Output(const std::string& port) {
  int p = block().FindOutput(port);
  if (p < 0) throw std::invalid_argument("no output '" + port + "'");
  return Output(p);
}

void BlockHarness::RefreshModes() {
  if (modes_frozen_ || block().num_modes() == 0) return;
  std::vector<double> x = ContinuousState();
  block().UpdateModes(context_->ViewOf(index_), nullptr,
                      context_->modes().data() + context_->mode_offset(index_), x.data());
}

std::vector<double> BlockHarness::ZeroCrossings() {
  std::vector<double> g(block().num_zero_crossings());
  block().CalcZeroCrossings(context_->ViewOf(index_), g.data());
  return g;
}

void BlockHarness::Cross(const std::vector<int>& crossed) {
  if (static_cast<int>(crossed.size()) != block().num_zero_crossings())
    throw std::invalid_argument("Cross: one entry per zero-crossing function");
  modes_frozen_ = true;
  double* x = context_->continuous_state().data() + diagram_->layout(index_).x_offset;
  block().UpdateModes(context_->ViewOf(index_), crossed.data(),
                      context_->modes().data() + context_->mode_offset(index_), x);
}

std::vector<double> BlockHarness::Modes() const {
  const double* m = context_->modes().data() + context_->mode_offset(index_);
  return {m, m + block().num_modes()};
}

std::vector<double> BlockHarness::Output(int port) {
  RefreshModes();
  std::vector<double> y(block().output(port).width);
  block().CalcOutput(context_->ViewOf(index_), port, y.data());
  std::copy(y.begin(), y.end(), context_->mutable_output({index_, port}));
  return y;
}

std::vector<double> BlockHarness::Derivatives() {
  RefreshModes();
  std::vector<double> xdot(block().num_continuous_states());
  block().CalcDerivatives(context_->ViewOf(index_), xdot.data());
  return xdot;
}

std::vector<double> BlockHarness::DiscreteUpdate(bool apply) {
  std::vector<double> next(block().num_discrete_states());
  block().CalcDiscreteUpdate(context_->ViewOf(index_), next.data(),
                             context_->abstract_state(index_));
  if (apply) SetDiscreteState(next);
  return next;
}

}  // namespace blockflow
