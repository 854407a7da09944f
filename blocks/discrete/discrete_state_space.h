// discrete_state_space: a discrete linear system with period sample_time.
//
//   u (m, columns of B)  ->  y (p, rows of C)
//
//   x[k+1] = A x[k] + B u[k],   y[k] = C x[k] + D u[k],   x[0] = initial
//
// At hit k the output is computed from x[k] and u[k], then the state
// advances. y feeds through from u only when D has a nonzero entry.
// Dimensions and parameters as in state_space (blocks/state_space.h).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class DiscreteStateSpace final : public Block {
 public:
  // Throws std::invalid_argument when the dimensions disagree. An empty D
  // (0 x 0) is zero; an empty `initial` is zero, one value is broadcast.
  DiscreteStateSpace(std::string name, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                     const Eigen::MatrixXd& c, const Eigen::MatrixXd& d,
                     std::vector<double> initial, SampleTime sample_time);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                          AbstractState* abstract) const override;

 private:
  int n_, m_, p_;
  int a_, b_, c_, d_ = -1, initial_;
};

}  // namespace blockflow
