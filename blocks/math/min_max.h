// min_max: the smallest or largest of its inputs, per channel, or of the
// elements of its one input (Simulink's MinMax).
//
//   inputs = 1:   u0 (width)                    ->  y (1)      y = min_k u0[k]
//   inputs = N:   u0, ..., u{N-1} (width each)  ->  y (width)  y[j] = min_k uk[j]
//
// (max likewise). Ties go to the first input (or element).
//
// Direct feedthrough; inherits its sample time. The mode of an output
// element is the index of the input (or element) it passes, held between
// crossings, so that y = u_sel is smooth in a solver's evaluations. The
// zero-crossing functions, one per candidate k of each output element,
// are g = u_sel - u_k for max and u_k - u_sel for min (>= 0 while the
// selection holds); one falling through zero is a candidate overtaking the
// selected one, which it then becomes (docs/semantics.md, "Zero crossings
// and modes").
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/min_max.h.
#pragma once

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class MinMax final : public Block {
 public:
  enum class Function { kMin, kMax };
  MinMax(std::string name, Function function, int num_inputs, int width,
         bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  // Candidate k of output element j.
  double Candidate(const BlockContext& c, int j, int k) const;
  // True when a beats b in this block's sense (a < b for min).
  bool Beats(double a, double b) const { return max_ ? a > b : a < b; }

  bool max_;
  int num_inputs_;
  int width_;
  int num_outputs_;     // elements of y: width, or 1 with one input
  int num_candidates_;  // per output element: num_inputs, or width with one input
};

}  // namespace blockflow
