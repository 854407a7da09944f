// When a block computes: its sample time (docs/semantics.md).
#pragma once

#include <string>

namespace blockflow {

struct SampleTime {
  enum class Kind {
    kContinuous,  // outputs at every solver evaluation, states integrated
    kDiscrete,    // outputs and updates at hits t_k = offset + k * period
    kConstant,    // outputs computed once
    kInherited,   // resolved from the blocks that drive its inputs
  };

  Kind kind = Kind::kInherited;
  double period = 0.0;
  double offset = 0.0;

  static SampleTime Continuous() { return {Kind::kContinuous, 0.0, 0.0}; }
  static SampleTime Constant() { return {Kind::kConstant, 0.0, 0.0}; }
  static SampleTime Inherited() { return {Kind::kInherited, 0.0, 0.0}; }
  static SampleTime Discrete(double period, double offset = 0.0) {
    return {Kind::kDiscrete, period, offset};
  }

  bool is_continuous() const { return kind == Kind::kContinuous; }
  bool is_discrete() const { return kind == Kind::kDiscrete; }
  bool is_constant() const { return kind == Kind::kConstant; }
  bool is_inherited() const { return kind == Kind::kInherited; }

  // Hit k of a discrete rate, computed from the integer k (never by
  // accumulating), so that there is no drift over long runs.
  double HitTime(long long k) const {
    return offset + static_cast<double>(k) * period;
  }

  // "continuous", "constant", "inherited", "discrete 0.02" or
  // "discrete 0.02 offset 0.01".
  std::string ToString() const;

  friend bool operator==(const SampleTime& a, const SampleTime& b) {
    return a.kind == b.kind && a.period == b.period && a.offset == b.offset;
  }
};

// Two times are one major step when they are this close (docs/semantics.md).
inline bool SameHit(double a, double b) {
  double scale = (a < 0 ? -a : a) > 1.0 ? (a < 0 ? -a : a) : 1.0;
  double d = a - b;
  return (d < 0 ? -d : d) <= 1e-12 * scale;
}

}  // namespace blockflow
