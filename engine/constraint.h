// What values a numeric parameter admits: its constraint (> 0, >= 0, a
// range) and whether it is a whole number. Stated once, in the parameter's
// declaration (its ParamSpec, engine/param_spec.h); the loader, the block's
// constructor (Block::DeclareParameter), Context::SetParameter and the
// studies check values against it.
#pragma once

#include <string>

namespace blockflow {

struct Constraint {
  enum class Kind { kNone, kPositive, kNonNegative, kRange };
  Kind kind = Kind::kNone;
  double lo = 0.0, hi = 0.0;

  static Constraint None() { return {}; }
  static Constraint Positive() { return {Kind::kPositive, 0, 0}; }
  static Constraint NonNegative() { return {Kind::kNonNegative, 0, 0}; }
  static Constraint Range(double lo, double hi) { return {Kind::kRange, lo, hi}; }

  bool Admits(double v) const;
  std::string ToString() const;  // "> 0", ">= 0", "in [0, 1]", ""
};

// The rule of one numeric parameter kept in a context.
struct ValueRule {
  Constraint constraint;
  bool integer = false;  // a whole number (a seed, a count)

  // "" when `v` is admitted, else what it must be: "must be > 0, got -1",
  // "must be a finite number, got NaN", "must be a whole number, got 2.5".
  std::string Check(double v) const;
};

}  // namespace blockflow
