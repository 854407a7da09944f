#include "blockflow/engine/random.h"

#include <cmath>
#include <numbers>

namespace blockflow {

double PortableRandom::Uniform() {
  const std::uint32_t a = NextRaw() >> 5;
  const std::uint32_t b = NextRaw() >> 6;
  return (static_cast<double>(a) * 67108864.0 + static_cast<double>(b)) / 9007199254740992.0;
}

double PortableRandom::Normal() {
  const double u1 = Uniform();
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace blockflow
