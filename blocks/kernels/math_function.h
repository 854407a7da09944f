// The kernel of math (blocks/math/math_function.h), for its Calc method and
// for compiled diagrams (docs/compiled.md): the value of one function,
// numbered as MathFunction::Function, and the check of its domain. The
// functions that check theirs (log, log10, sqrt, pow, reciprocal, asin,
// acos, rem) are refused outside it by the block, which throws; a
// compiled diagram computes them when every channel is inside
// (MathFunctionInDomain) and otherwise calls the block through the
// interpreter, which throws the same.
#pragma once

#include "blockflow/blocks/kernels/kernel.h"

#include <cmath>

namespace blockflow::kernels {

namespace math_function {
enum : int {
  kExp, kLog, kLog10, kSqrt, kPow, kSquare, kReciprocal,
  kSin, kCos, kTan, kAsin, kAcos, kAtan, kAtan2,
  kSinh, kCosh, kTanh, kHypot, kRem, kMod,
};
}  // namespace math_function

BLOCKFLOW_KERNEL double MathFunctionValue(int function, double u, double v) {
  namespace f = math_function;
  switch (function) {
    case f::kExp: return std::exp(u);
    case f::kLog: return std::log(u);
    case f::kLog10: return std::log10(u);
    case f::kSqrt: return std::sqrt(u);
    case f::kPow: return std::pow(u, v);
    case f::kSquare: return u * u;
    case f::kReciprocal: return 1.0 / u;
    case f::kSin: return std::sin(u);
    case f::kCos: return std::cos(u);
    case f::kTan: return std::tan(u);
    case f::kAsin: return std::asin(u);
    case f::kAcos: return std::acos(u);
    case f::kAtan: return std::atan(u);
    case f::kAtan2: return std::atan2(u, v);
    case f::kSinh: return std::sinh(u);
    case f::kCosh: return std::cosh(u);
    case f::kTanh: return std::tanh(u);
    case f::kHypot: return std::hypot(u, v);
    case f::kRem: return std::fmod(u, v);
    case f::kMod: {
      if (v == 0.0) return u;
      const double r = std::fmod(u, v);
      return r != 0.0 && (r < 0.0) != (v < 0.0) ? r + v : r;
    }
  }
  return NAN;  // not reached: every function is a case
}

// Why u (and v) lie outside the function's domain, or nullptr when they
// do not (always, for a function without a check).
BLOCKFLOW_KERNEL const char* MathFunctionDomainError(int function, double u, double v) {
  namespace f = math_function;
  switch (function) {
    case f::kLog: return u > 0.0 ? nullptr : "log of an input <= 0";
    case f::kLog10: return u > 0.0 ? nullptr : "log10 of an input <= 0";
    case f::kSqrt: return u >= 0.0 ? nullptr : "sqrt of an input < 0";
    case f::kPow:
      if (u < 0.0 && v != std::trunc(v)) return "pow of an input < 0 to a power that is not a whole number";
      return u == 0.0 && v < 0.0 ? "pow of 0 to a power < 0" : nullptr;
    case f::kReciprocal: return u == 0.0 ? "reciprocal of 0" : nullptr;
    case f::kAsin: return std::abs(u) <= 1.0 ? nullptr : "asin of an input outside [-1, 1]";
    case f::kAcos: return std::abs(u) <= 1.0 ? nullptr : "acos of an input outside [-1, 1]";
    case f::kRem: return v == 0.0 ? "rem by a divisor v = 0" : nullptr;
    default: return nullptr;
  }
}

// Every channel inside the domain.
BLOCKFLOW_KERNEL bool MathFunctionInDomain(int function, int width, const double* u, const double* v) {
  for (int i = 0; i < width; ++i)
    if (MathFunctionDomainError(function, u[i], v ? v[i] : 0.0)) return false;
  return true;
}

// v is null for a function of u alone.
BLOCKFLOW_KERNEL void MathFunctionOutput(int function, int width, const double* u, const double* v, double* y) {
  for (int i = 0; i < width; ++i) y[i] = MathFunctionValue(function, u[i], v ? v[i] : 0.0);
}

}  // namespace blockflow::kernels
