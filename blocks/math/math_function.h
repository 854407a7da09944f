// math: one elementary function per channel (Simulink's Math Function and
// Trigonometric Function in one block), chosen by `function`.
//
//   u (width)             ->  y (width)   exp, log, log10, sqrt, square,
//                                         reciprocal, sin, cos, tan, asin,
//                                         acos, atan, sinh, cosh, tanh
//   u (width), v (width)  ->  y (width)   pow (u^v), atan2 (atan2(u, v):
//                                         u the ordinate, v the abscissa),
//                                         hypot, rem, mod
//
//   rem(u, v) = u - fix(u / v) v   (the sign of u; MATLAB's rem)
//   mod(u, v) = u - floor(u / v) v (the sign of v; mod(u, 0) = u, MATLAB's)
//
// A value outside the function's domain (log or log10 of u <= 0, sqrt of
// u < 0, asin or acos of |u| > 1, reciprocal of 0, pow of u < 0 to a
// non-integer v or of 0 to v < 0, rem by 0) stops the run with the time
// and the block named, rather than passing NaN or an infinity on. It is
// thrown as a RecoverableRhsError, so that an adaptive solver whose trial
// step strays outside the domain retries with a smaller step; at a major
// step, or when the solver cannot recover, it ends the run.
//
// Direct feedthrough; inherits its sample time; no zero crossings (rem and
// mod jump where u / v is a whole number, as Simulink's block they are not
// located).
//
// The values are computed by blocks/kernels/math_function.h; the functions
// that never fail have a compiled form (docs/compiled.md), those that check
// their domain stay interpreted, since compiled code cannot throw.
#pragma once

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class MathFunction final : public Block {
 public:
  enum class Function {
    kExp, kLog, kLog10, kSqrt, kPow, kSquare, kReciprocal,
    kSin, kCos, kTan, kAsin, kAcos, kAtan, kAtan2,
    kSinh, kCosh, kTanh, kHypot, kRem, kMod,
  };
  MathFunction(std::string name, Function function, int width);

  // The function of a `function` name ("atan2"); throws
  // std::invalid_argument for an unknown one.
  static Function FunctionNamed(const std::string& name);
  // True for pow, atan2, hypot, rem and mod (which read u and v).
  static bool TakesTwoInputs(Function function);

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;
  bool EmitOutput(BlockCode& code, int port) const override;

 private:
  [[noreturn]] void FailDomain(const char* problem, int channel, double u) const;
  // Whether the function checks its domain (log, log10, sqrt, pow,
  // reciprocal, asin, acos, rem): it may throw, and has no compiled form.
  bool ChecksDomain() const;
  // Throws through FailDomain when (u, v) of channel i is outside the domain.
  void CheckDomain(double u, double v, int i) const;

  Function function_;
  int width_;
};

}  // namespace blockflow
