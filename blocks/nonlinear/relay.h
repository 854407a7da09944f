// relay: an on/off switch with hysteresis, per channel (Simulink's Relay).
//
//   u (width)  ->  y (width)
//
// On when u >= on_point, off when u <= off_point (off_point <= on_point),
// unchanged in between; y = on_value when on, off_value when off. It starts
// on when u(0) >= on_point. Two zero crossings a channel (u - on_point
// rising, u - off_point falling); the mode is the on/off state
// (docs/semantics.md, "Zero crossings and modes").
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/relay.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Relay final : public Block {
 public:
  struct Points {
    std::vector<double> on_point, off_point, on_value, off_value;
  };
  Relay(std::string name, Points points, int width, bool locate_crossings = true);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  void CalcZeroCrossings(const BlockContext& c, double* g) const override;
  void UpdateModes(const BlockContext& c, const int* crossed, double* mode, double* x) const override;

 private:
  int width_;
  int on_point_, off_point_, on_value_, off_value_;
};

}  // namespace blockflow
