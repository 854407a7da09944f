// transfer_function: a continuous SISO transfer function, per channel.
//
//   u (width)  ->  y (width), each channel its own copy of
//
//          num[0] s^m + ... + num[m]
//   H(s) = ---------------------------,   m <= n, den[0] != 0
//          den[0] s^n + ... + den[n]
//
// Realised in controllable canonical form with n states per channel. With
// a_k = den[k] / den[0] and b_k the numerator over den[0], padded in front
// to n + 1 terms:
//
//   x_i' = x_{i+1}  (i < n-1),   x_{n-1}' = u - sum_k a_k x_{n-k}
//   y = b_0 u + sum_k (b_k - b_0 a_k) x_{n-k}                  (k = 1..n)
//
// so x_0 is the output of 1/den(s) and the initial state is zero. y feeds
// through from u only when deg num = deg den (leading zeros of num do not
// count). num and den are parameters in the context, as written; the
// coefficients above (b_0, b_k - b_0 a_k, a_k) are computed from them once
// per run, as its run constants, so that an evaluation divides nothing
// (docs/semantics.md, "Initial outputs": parameters hold their values for
// the whole of a run). The kernel is blocks/kernels/transfer_function.h.
#pragma once

#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class TransferFunction final : public Block {
 public:
  // Coefficients highest power first. Throws std::invalid_argument if
  // den[0] is 0 or the function is improper.
  TransferFunction(std::string name, std::vector<double> num, std::vector<double> den,
                   int width = 1);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  void CalcDerivatives(const BlockContext& c, double* xdot) const override;
  RhsBatch RhsBatchFor(const BlockContext& c, const int* ports, int n, bool derivatives) const override;
  void CalcRunConstants(const BlockContext& c, double* k) const override;
  bool EmitOutput(BlockCode& code, int port) const override;
  bool EmitDerivatives(BlockCode& code) const override;

 private:
  // b_k (k = 0..n): the numerator over den[0], padded in front to n + 1 terms.
  double NumeratorTerm(const double* num, double inv_den0, int k) const;

  int width_;
  int order_;       // n, the degree of den
  int num_offset_;  // n - deg num: where num[0] sits among b_0..b_n
  int num_, den_;
};

}  // namespace blockflow
