// Owen-scrambled Sobol points keyed by pixel, sample, depth and node.
#include "core/sampler.h"

#include <algorithm>
#include <array>
#include <bit>

namespace pf {
namespace {

constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

float toUnitFloat(uint32_t bits) {
  return std::min(static_cast<float>(bits) * 0x1p-32f, kOneMinusEpsilon);
}

// Laine-Karras style permutation as improved by Burley: flips each bit
// depending only on the bits below it (an Owen scramble of the reversed value).
uint32_t laineKarrasPermutation(uint32_t x, uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

}  // namespace

uint32_t reverseBits32(uint32_t v) {
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
  v = ((v >> 8) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8);
  return (v >> 16) | (v << 16);
}

// Second Sobol dimension (generator matrix of the primitive polynomial x + 1):
// direction numbers v_0 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1); XOR those of
// the set bits of the index, visiting only the set bits (a hot path).
uint32_t sobolDimension1(uint32_t index) {
  static constexpr auto kDirections = [] {
    std::array<uint32_t, 32> v{};
    v[0] = 1u << 31;
    for (int k = 1; k < 32; ++k) v[k] = v[k - 1] ^ (v[k - 1] >> 1);
    return v;
  }();
  uint32_t result = 0;
  for (; index; index &= index - 1) result ^= kDirections[std::countr_zero(index)];
  return result;
}

uint32_t nestedUniformScramble(uint32_t x, uint32_t seed) {
  return reverseBits32(laineKarrasPermutation(reverseBits32(x), seed));
}

Vec2 sample2D(SampleKey key, uint32_t index) {
  uint64_t h = mixBits(key.value);
  uint32_t shuffleSeed = static_cast<uint32_t>(h);
  uint32_t xSeed = static_cast<uint32_t>(h >> 32);
  uint32_t ySeed = static_cast<uint32_t>(mixBits(h + 1));
  uint32_t shuffled = nestedUniformScramble(index, shuffleSeed);
  uint32_t x = nestedUniformScramble(reverseBits32(shuffled), xSeed);
  uint32_t y = nestedUniformScramble(sobolDimension1(shuffled), ySeed);
  return Vec2(toUnitFloat(x), toUnitFloat(y));
}

float sample1D(SampleKey key, uint32_t index) {
  uint64_t h = mixBits(key.value ^ 0x51ed270b27e1f3a5ull);
  uint32_t shuffled = nestedUniformScramble(index, static_cast<uint32_t>(h));
  return toUnitFloat(
      nestedUniformScramble(reverseBits32(shuffled), static_cast<uint32_t>(h >> 32)));
}

}  // namespace pf
