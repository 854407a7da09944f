// The portable random stream of docs/semantics.md#random-streams: bit-identical across
// compilers and platforms, because nothing here is left to the standard
// library's distributions.
//
// - raw: 32-bit Mersenne Twister MT19937 seeded with `seed` (std::mt19937 is
//   specified exactly by the standard; numpy's RandomState(seed) gives the
//   same stream);
// - Uniform(): (a * 67108864 + b) / 9007199254740992 with a = next() >> 5,
//   b = next() >> 6, in [0, 1) with 53-bit resolution (genrand_res53);
// - Normal(): basic Box-Muller from two uniforms drawn in that order,
//   z = sqrt(-2 ln(1 - u1)) cos(2 pi u2), one normal per pair.
#pragma once

#include <cstdint>
#include <random>

namespace blockflow {

class PortableRandom {
 public:
  explicit PortableRandom(std::uint32_t seed = 5489u) : engine_(seed) {}

  void Seed(std::uint32_t seed) { engine_.seed(seed); }
  std::uint32_t NextRaw() { return static_cast<std::uint32_t>(engine_()); }
  double Uniform();
  double Normal();

 private:
  std::mt19937 engine_;
};

}  // namespace blockflow
