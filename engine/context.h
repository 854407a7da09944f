// Everything that changes during one run of a diagram: time, continuous and
// discrete states, every output port's current (or held) value, the numeric
// parameters and any abstract state. The Simulator owns one; blocks see it
// through BlockContext views.
//
// A Context is move-only: the input tables point into its own buffers.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/diagram.h"

namespace blockflow {

class Context {
 public:
  explicit Context(const Diagram& diagram);
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const Diagram& diagram() const { return *diagram_; }

  double time() const { return time_; }
  void set_time(double t) { time_ = t; }

  std::vector<double>& continuous_state() { return x_; }
  const std::vector<double>& continuous_state() const { return x_; }
  std::vector<double>& discrete_state() { return xd_; }
  const std::vector<double>& discrete_state() const { return xd_; }
  // Every block's modes (Block::num_modes()), block b's at mode_offset(b).
  std::vector<double>& modes() { return modes_; }
  const std::vector<double>& modes() const { return modes_; }
  int mode_offset(int b) const { return diagram_->layout(b).mode_offset; }

  // The current value of an output port (width of the port).
  const double* output(PortRef port) const {
    return outputs_.data() + diagram_->OutputOffset(port);
  }
  double* mutable_output(PortRef port) {
    return outputs_.data() + diagram_->OutputOffset(port);
  }
  // Every output port's value, at Diagram::OutputOffset().
  const double* output_buffer() const { return outputs_.data(); }
  double* mutable_output_buffer() { return outputs_.data(); }
  // Every parameter's value, at Diagram::ParameterOffset(), and every run
  // constant, at BlockLayout::k_offset (what a compiled schedule reads).
  const double* parameter_buffer() const { return params_.data(); }
  const double* run_constant_buffer() const { return constants_.data(); }

  // A parameter's current value.
  std::span<const double> parameter(int block, int param) const;
  // Overrides a parameter; `value` has the declared size, or one value that
  // is used for every entry, and every entry satisfies the parameter's rule
  // (ParameterDecl::rule: its constraint, a whole number). Throws
  // std::invalid_argument, changing nothing, otherwise. Takes
  // effect for what is computed next; call ResetState() to apply it to
  // initial states.
  void SetParameter(int block, int param, std::span<const double> value);
  void SetParameterElement(int block, int param, int index, double value);
  // Whether the parameter may change from run to run: this context has
  // had it set (SetParameter, SetParameterElement; ResetParameters does
  // not undo that), or it was declared tunable. A compiled schedule reads
  // a tunable parameter at run time and inlines the others
  // (docs/compiled.md#inlined-parameters).
  bool parameter_tunable(int block, int param) const {
    return tunable_[diagram_->layout(block).param_begin + param] != 0;
  }
  void DeclareTunable(int block, int param) { tunable_[diagram_->layout(block).param_begin + param] = 1; }

  // Sets every parameter back to the value its block was built with.
  void ResetParameters();

  // Sets time to 0, every block's run constants from the current parameters
  // and every state to its initial value; modes to 0 (the simulator sets
  // them from the signals).
  void ResetState();

  // A view for block `b`'s Calc methods at time t, with continuous states
  // read from x_base (the solver's vector during an evaluation).
  BlockContext ViewOf(int b, double t, const double* x_base) const {
    const BlockLayout& l = diagram_->layout(b);
    return BlockContext(t, input_ptrs_.data() + l.input_begin,
                        x_base + l.x_offset, xd_.data() + l.xd_offset,
                        param_ptrs_.data() + l.param_begin,
                        abstract_[b].get(), modes_.data() + l.mode_offset,
                        constants_.data() + l.k_offset);
  }
  BlockContext ViewOf(int b) const { return ViewOf(b, time_, x_.data()); }

  AbstractState* abstract_state(int b) { return abstract_[b].get(); }

 private:
  const Diagram* diagram_;
  double time_ = 0.0;
  std::vector<double> x_;
  std::vector<double> xd_;
  std::vector<double> modes_;
  std::vector<double> outputs_;
  std::vector<double> params_;
  std::vector<double> constants_;
  std::vector<const double*> input_ptrs_;
  std::vector<const double*> param_ptrs_;
  std::vector<char> tunable_;  // per parameter, as param_ptrs_: parameter_tunable()
  std::vector<std::unique_ptr<AbstractState>> abstract_;
};

}  // namespace blockflow
