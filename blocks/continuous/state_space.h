// state_space: a continuous linear system.
//
//   u (m, columns of B)  ->  y (p, rows of C)
//
//   x' = A x + B u,   y = C x + D u,   x(0) = initial
//
// A is n x n, B n x m, C p x n, D p x m (zero when absent). y feeds through
// from u only when D has a nonzero entry, so a strictly proper plant breaks
// an algebraic loop. A, B, C, initial (and D when nonzero) are row-major
// parameters in the context, so a run may override them; D's zero pattern
// is fixed when the block is made (a zero D is no parameter at all). The
// kernel is blocks/kernels/state_space.h.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "blockflow/blocks/kernels/state_space.h"
#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class StateSpace final : public Block {
 public:
  // Throws std::invalid_argument when the dimensions disagree. An empty D
  // (0 x 0) is zero; an empty `initial` is zero, one value is broadcast.
  StateSpace(std::string name, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
             const Eigen::MatrixXd& c, const Eigen::MatrixXd& d = {},
             std::vector<double> initial = {});

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDerivatives(const BlockContext& c, double* xdot) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  bool EmitDerivatives(BlockCode& code) const override;

 private:
  int n_, m_, p_;
  int a_, b_, c_, d_ = -1, initial_;
};

// What state_space and discrete_state_space share.
namespace state_space {

// The matrices, checked: D zero when empty, initial broadcast to n values.
struct Matrices {
  Eigen::MatrixXd a, b, c, d;
  std::vector<double> initial;
};

// Called with the offending parameter and what is wrong with it.
using OnError = std::function<void(const char* param, const std::string& message)>;
// Checks dimensions: calls on_error (which may throw its own error), then
// throws std::invalid_argument naming the bad matrix.
Matrices Checked(Eigen::MatrixXd a, Eigen::MatrixXd b, Eigen::MatrixXd c, Eigen::MatrixXd d,
                 std::vector<double> initial, const OnError& on_error = nullptr);
// Reads A, B, C, D and initial; fails at the offending parameter.
Matrices FromArgs(const BlockArgs& args);
std::vector<double> RowMajor(const Eigen::MatrixXd& m);
// The parameters of both blocks, each declared once: the descriptors'
// rows and the constructors' declarations.
struct Specs {
  ParamSpec a, b, c, d, initial;
};
const Specs& ParamSpecs();
// The specs A, B, C, D, initial, for descriptors.
std::vector<ParamSpec> Params();

// out = M v (+ out when `accumulate`), M row-major rows x cols.
inline void MultiplyRowMajor(const double* m, int rows, int cols, const double* v, double* out,
                             bool accumulate) {
  kernels::StateSpaceMultiply(m, rows, cols, v, out, accumulate);
}

}  // namespace state_space
}  // namespace blockflow
