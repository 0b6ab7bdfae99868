// The sampler's textbook form: Owen-scrambled Sobol points computed bit by bit,
// exactly as the production sampler (core/sampler.h) defined them before it was
// made fast. Kept so tests can prove the fast form returns the same bits, and
// so bench/sampler_bench can time one against the other.
#pragma once

#include <algorithm>
#include <cstdint>

#include "core/hash.h"
#include "core/math.h"
#include "core/sampler.h"

namespace pf::reference {

inline uint32_t reverseBits32(uint32_t v) {
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
  v = ((v >> 8) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8);
  return (v >> 16) | (v << 16);
}

// Second Sobol dimension: v_0 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1), XORed
// over the set bits of the index.
inline uint32_t sobolDimension1(uint32_t index) {
  uint32_t result = 0, v = 1u << 31;
  for (int k = 0; k < 32; ++k, v ^= v >> 1)
    if (index & (1u << k)) result ^= v;
  return result;
}

// The scramble itself did not change: the production laineKarrasPermutation.
inline uint32_t nestedUniformScramble(uint32_t x, uint32_t seed) {
  return reverseBits32(pf::laineKarrasPermutation(reverseBits32(x), seed));
}

inline float toUnitFloat(uint32_t bits) {
  return std::min(static_cast<float>(bits) * 0x1p-32f, 0x1.fffffep-1f);
}

inline Vec2 sample2D(uint64_t keyValue, uint32_t index) {
  uint64_t h = mixBits(keyValue);
  uint32_t shuffleSeed = static_cast<uint32_t>(h);
  uint32_t xSeed = static_cast<uint32_t>(h >> 32);
  uint32_t ySeed = static_cast<uint32_t>(mixBits(h + 1));
  uint32_t shuffled = nestedUniformScramble(index, shuffleSeed);
  uint32_t x = nestedUniformScramble(reverseBits32(shuffled), xSeed);
  uint32_t y = nestedUniformScramble(sobolDimension1(shuffled), ySeed);
  return Vec2(toUnitFloat(x), toUnitFloat(y));
}

inline float sample1D(uint64_t keyValue, uint32_t index) {
  uint64_t h = mixBits(keyValue ^ 0x51ed270b27e1f3a5ull);
  uint32_t shuffled = nestedUniformScramble(index, static_cast<uint32_t>(h));
  return toUnitFloat(
      nestedUniformScramble(reverseBits32(shuffled), static_cast<uint32_t>(h >> 32)));
}

}  // namespace pf::reference
