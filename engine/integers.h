// Whole numbers from untrusted text and YAML numbers, with their range
// checked before any conversion (a cast of 1e300 to long is undefined).
#pragma once

#include <optional>
#include <string_view>

namespace blockflow {

// `v` when it is a whole number in [lo, hi], else nothing.
std::optional<long long> ExactInteger(double v, long long lo, long long hi);

// A decimal number written with digits only (an optional leading '-'), in
// [lo, hi]; "1e3", "2x", "" and " 3" are not.
std::optional<long long> ParseInteger(std::string_view text, long long lo, long long hi);

}  // namespace blockflow
