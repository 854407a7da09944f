#include "blockflow/engine/context.h"

#include <algorithm>
#include <stdexcept>

namespace blockflow {

Context::Context(const Diagram& diagram) : diagram_(&diagram) {
  const int nb = diagram.num_blocks();
  x_.assign(diagram.num_continuous_states(), 0.0);
  xd_.assign(diagram.num_discrete_states(), 0.0);
  outputs_.assign(diagram.output_buffer_size(), 0.0);
  params_.assign(diagram.num_parameter_values(), 0.0);
  constants_.assign(diagram.num_run_constants(), 0.0);
  abstract_.resize(nb);
  modes_.assign(diagram.num_modes(), 0.0);

  for (int b = 0; b < nb; ++b) {
    const Block& block = diagram.block(b);
    for (int i = 0; i < block.num_inputs(); ++i)
      input_ptrs_.push_back(outputs_.data() + diagram.InputSourceOffset(b, i));
    for (int p = 0; p < block.num_parameters(); ++p) {
      const std::vector<double>& v = block.parameter(p).value;
      double* dst = params_.data() + diagram.ParameterOffset(b, p);
      std::copy(v.begin(), v.end(), dst);
      param_ptrs_.push_back(dst);
    }
    abstract_[b] = block.AllocateAbstractState();
  }
  tunable_.assign(param_ptrs_.size(), 0);
  ResetState();
}

std::span<const double> Context::parameter(int block, int param) const {
  const double* p = params_.data() + diagram_->ParameterOffset(block, param);
  return {p, diagram_->block(block).parameter(param).value.size()};
}

void Context::SetParameter(int block, int param, std::span<const double> value) {
  const Block& b = diagram_->block(block);
  const size_t n = b.parameter(param).value.size();
  if (value.size() != n && value.size() != 1) {
    throw std::invalid_argument(
        "parameter " + b.name() + "." + b.parameter(param).name + " has " +
        std::to_string(n) + " values, got " + std::to_string(value.size()));
  }
  const ParameterDecl& decl = b.parameter(param);
  for (double v : value)
    if (std::string problem = decl.rule.Check(v); !problem.empty())
      throw std::invalid_argument("parameter " + b.name() + "." + decl.name + " " + problem);
  double* dst = params_.data() + diagram_->ParameterOffset(block, param);
  for (size_t i = 0; i < n; ++i) dst[i] = value.size() == 1 ? value[0] : value[i];
  DeclareTunable(block, param);
}

void Context::SetParameterElement(int block, int param, int index, double value) {
  const Block& b = diagram_->block(block);
  const int n = static_cast<int>(b.parameter(param).value.size());
  if (index < 0 || index >= n) {
    throw std::invalid_argument("parameter " + b.name() + "." +
                                b.parameter(param).name + " has no element " +
                                std::to_string(index));
  }
  if (std::string problem = b.parameter(param).rule.Check(value); !problem.empty())
    throw std::invalid_argument("parameter " + b.name() + "." + b.parameter(param).name + "[" +
                                std::to_string(index) + "] " + problem);
  params_[diagram_->ParameterOffset(block, param) + index] = value;
  DeclareTunable(block, param);
}

void Context::ResetParameters() {
  for (int b = 0; b < diagram_->num_blocks(); ++b) {
    const Block& block = diagram_->block(b);
    for (int p = 0; p < block.num_parameters(); ++p) {
      const std::vector<double>& v = block.parameter(p).value;
      std::copy(v.begin(), v.end(), params_.data() + diagram_->ParameterOffset(b, p));
    }
  }
}

void Context::ResetState() {
  time_ = 0.0;
  std::fill(modes_.begin(), modes_.end(), 0.0);
  for (int b = 0; b < diagram_->num_blocks(); ++b) {
    const BlockLayout& l = diagram_->layout(b);
    diagram_->block(b).CalcRunConstants(ViewOf(b), constants_.data() + l.k_offset);
    diagram_->block(b).SetInitialState(ViewOf(b), x_.data() + l.x_offset,
                                       xd_.data() + l.xd_offset,
                                       abstract_[b].get());
  }
}

}  // namespace blockflow
