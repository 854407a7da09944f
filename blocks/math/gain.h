// gain: y = k u, with k a scalar, one value per channel, or a matrix.
//
//   u (width, or columns of k)  ->  y (width, or rows of k)
//
// Direct feedthrough; inherits its sample time.
//
// Its kernel, for the interpreter and for compiled diagrams
// (docs/compiled.md): blocks/kernels/gain.h.
#pragma once

#include <Eigen/Dense>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class Gain final : public Block {
 public:
  // Elementwise gain: k has 1 or `width` values.
  Gain(std::string name, std::vector<double> k, int width);
  // Matrix gain y = K u.
  Gain(std::string name, const Eigen::MatrixXd& k);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  RhsBatch RhsBatchFor(const BlockContext& c, const int* ports, int n, bool derivatives) const override;

 private:
  int k_;
  bool matrix_;
  int rows_, cols_;
};

}  // namespace blockflow
