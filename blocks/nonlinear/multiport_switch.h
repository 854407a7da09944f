// multiport_switch: a control input selects one of N data inputs
// (Simulink's Multiport Switch, with contiguous data port order).
//
//   control (1), u0, ..., u{N-1} (width each)  ->  y (width)
//
//   n = trunc(control)             (toward zero, as Simulink)
//   y = u{n-1}   indexing: one_based (control 1 selects u0; the default)
//   y = u{n}     indexing: zero_based
//
// A control that selects no data input is an error of the run, raised
// when the selection changes (out_of_range: error, Simulink's default
// diagnostic), or picks the nearest end, u0 or u{N-1} (out_of_range: clip). Direct feedthrough from
// every input; inherits its sample time. The mode is n, held between
// crossings; two zero crossings move it, at the control values where
// trunc(control) changes next above and below (docs/semantics.md, "Zero
// crossings and modes").
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/multiport_switch.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class MultiportSwitch final : public Block {
 public:
  enum class Indexing { kOneBased, kZeroBased };
  enum class OutOfRange { kError, kClip };
  MultiportSwitch(std::string name, int num_inputs, Indexing indexing, OutOfRange out_of_range,
                  int width, bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  int num_inputs_;
  int base_;  // the control value that selects u0
  OutOfRange out_of_range_;
  int width_;
};

}  // namespace blockflow
