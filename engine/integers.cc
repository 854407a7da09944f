#include "blockflow/engine/integers.h"

#include <charconv>
#include <cmath>

namespace blockflow {

std::optional<long long> ExactInteger(double v, long long lo, long long hi) {
  // Compared as doubles first: every long long converts to a double, and a
  // double outside [lo, hi] is never cast.
  if (!std::isfinite(v) || v != std::floor(v)) return std::nullopt;
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) return std::nullopt;
  // hi = 2^63 - 1 rounds up to 2^63 as a double: that one value is refused.
  if (v >= 9223372036854775807.0) return std::nullopt;
  const long long n = static_cast<long long>(v);
  if (n < lo || n > hi) return std::nullopt;
  return n;
}

std::optional<long long> ParseInteger(std::string_view text, long long lo, long long hi) {
  if (text.empty()) return std::nullopt;
  long long n = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, n);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  if (n < lo || n > hi) return std::nullopt;
  return n;
}

}  // namespace blockflow
