// Quantities written with a unit ("57 deg", "20 ms", "3000 rpm",
// "1000 rad/s", "0.094 kg*m^2"), converted to SI.
//
// A unit is a product of known units with optional integer powers,
// separated by '*', '/' or a space ("N*m", "N m", "rad/s^2", "kg*m^2").
// The angle is a base dimension of its own, so "57 m" is refused where an
// angle is expected, while "rad/s" and "rpm" agree.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace blockflow {

// Exponents of metre, kilogram, second and radian.
struct Dimension {
  std::array<int, 4> exp{0, 0, 0, 0};
  friend bool operator==(const Dimension&, const Dimension&) = default;
  std::string ToString() const;  // "kg*m^2/s", "1" when dimensionless
};

struct UnitFactor {
  double factor = 1.0;  // SI value of one of this unit
  Dimension dimension;
};

// Parses a unit expression; returns nullopt and sets *error if it is not
// one.
std::optional<UnitFactor> ParseUnit(std::string_view unit, std::string* error);

// Splits "57 deg" into its number and its unit; returns false if the text
// does not start with a number. The unit may be empty.
bool SplitQuantity(std::string_view text, double* number, std::string* unit);

}  // namespace blockflow
