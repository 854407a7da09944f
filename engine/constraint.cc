#include "blockflow/engine/constraint.h"

#include <cmath>
#include <sstream>

namespace blockflow {

bool Constraint::Admits(double v) const {
  switch (kind) {
    case Kind::kNone: return true;
    case Kind::kPositive: return v > 0.0;
    case Kind::kNonNegative: return v >= 0.0;
    case Kind::kRange: return v >= lo && v <= hi;
  }
  return true;
}

std::string Constraint::ToString() const {
  std::ostringstream os;
  os.precision(12);
  switch (kind) {
    case Kind::kNone: return "";
    case Kind::kPositive: return "> 0";
    case Kind::kNonNegative: return ">= 0";
    case Kind::kRange: os << "in [" << lo << ", " << hi << "]"; return os.str();
  }
  return "";
}

std::string ValueRule::Check(double v) const {
  // Most values are admitted: no text is made for them.
  if (std::isfinite(v) && (!integer || v == std::floor(v)) && constraint.Admits(v)) return {};
  std::ostringstream os;
  os.precision(12);
  if (!std::isfinite(v)) {
    os << "must be a finite number, got " << (std::isnan(v) ? "NaN" : "infinity");
  } else if (integer && v != std::floor(v)) {
    os << "must be a whole number, got " << v;
  } else if (!constraint.Admits(v)) {
    os << "must be " << constraint.ToString() << ", got " << v;
  }
  return os.str();
}

}  // namespace blockflow
