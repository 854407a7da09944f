// The relations of relational_operator and compare_to_constant (not a
// block): a < b and its kin, and what a zero crossing of a - b does to
// the held result.
#pragma once

#include <string>
#include <vector>

namespace blockflow {

enum class Relation { kEq, kNe, kLt, kLe, kGt, kGe };

// The `operator` choices: "==", "~=" (also "!="), "<", "<=", ">", ">=".
const std::vector<std::string>& RelationNames();
// Throws std::invalid_argument for a name not in RelationNames().
Relation RelationNamed(const std::string& name);

inline bool Holds(Relation r, double a, double b) {
  switch (r) {
    case Relation::kEq: return a == b;
    case Relation::kNe: return a != b;
    case Relation::kLt: return a < b;
    case Relation::kLe: return a <= b;
    case Relation::kGt: return a > b;
    case Relation::kGe: return a >= b;
  }
  return false;
}

// An ordering (<, <=, >, >=) switches where a - b changes sign, and is
// given a zero crossing there; == and ~= hold or fail only at the instants
// a = b of a continuous signal, and are read from the signals.
inline bool IsOrdering(Relation r) { return r != Relation::kEq && r != Relation::kNe; }

// The result of an ordering after a - b rose (+1) or fell (-1) through 0.
inline double ResultAfterCrossing(Relation r, int direction) {
  const bool above = direction > 0;
  return (r == Relation::kGt || r == Relation::kGe) == above ? 1.0 : 0.0;
}

}  // namespace blockflow
