// Deterministic low-discrepancy sampling: Owen-scrambled 2D Sobol points with
// a hash-shuffled index (Burley 2020, "Practical Hash-based Owen Scrambling").
// Every pattern is addressed by a key built from (pixel, depth, shader node,
// purpose) and an index, so results never depend on threads or tile order.
#pragma once

#include <cstdint>

#include "core/hash.h"
#include "core/math.h"

namespace pf {

// What a sample pattern is for; part of the key so patterns are decorrelated.
enum class SamplePurpose : uint32_t {
  PixelFilter = 1,
  Lens,
  LightArea,
  Occlusion,
  Glossy,
  GlossyDispersion,
  FinalGather,
  Environment,
  ShutterTime,  // when over the shutter a camera sample flies (motion blur)
  User = 100,
};

struct SampleKey {
  uint64_t value = 0;

  static SampleKey forPixel(int x, int y) {
    return SampleKey{hashValues(static_cast<uint64_t>(static_cast<uint32_t>(x)),
                                static_cast<uint64_t>(static_cast<uint32_t>(y)))};
  }
  // Derives the key of a sub-pattern (depth, node id, purpose, light index ...).
  SampleKey with(uint64_t v) const { return SampleKey{hashCombine(value, v)}; }
  SampleKey with(SamplePurpose p) const { return with(static_cast<uint64_t>(p) << 32); }
};

// Building blocks, exposed for tests.
inline uint32_t reverseBits32(uint32_t v) {
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
  return __builtin_bswap32(v);  // the byte order, in one instruction
}

// Laine-Karras style permutation as improved by Burley: flips each bit
// depending only on the bits below it (an Owen scramble of the reversed value).
inline uint32_t laineKarrasPermutation(uint32_t x, uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

inline uint32_t nestedUniformScramble(uint32_t x, uint32_t seed) {
  return reverseBits32(laineKarrasPermutation(reverseBits32(x), seed));
}

// The second Sobol dimension (generator matrix of the primitive polynomial x + 1: direction
// numbers v_0 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1), XORed over the set bits of the index).
uint32_t sobolDimension1(uint32_t index);

namespace detail {

// sample2D needs the second dimension of the *reversed* shuffled index, reversed again:
// reverse(sobol1(reverse(w))).
inline uint32_t reversedSobol1OfReversed(uint32_t w) {
  // Bit p of the Sobol point gets index bit q iff C(31 - q, 31 - p) is odd, which by Lucas'
  // theorem is iff q's bits are a subset of p's: a subset-XOR transform over the five bits
  // of the position, five shift-and-XOR steps (no table lookups, so it vectorizes without
  // gathers), then the reversal. Equal to the table form (sampler_test).
  w ^= (w << 1) & 0xaaaaaaaau;
  w ^= (w << 2) & 0xccccccccu;
  w ^= (w << 4) & 0xf0f0f0f0u;
  w ^= (w << 8) & 0xff00ff00u;
  w ^= (w << 16) & 0xffff0000u;
  return reverseBits32(w);
}

inline float toUnitFloat(uint32_t bits) {
  constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;
  const float f = static_cast<float>(bits) * 0x1p-32f;
  return f < kOneMinusEpsilon ? f : kOneMinusEpsilon;
}

}  // namespace detail

// One 2D pattern: its three scramble seeds derived once from the key, so a
// shader's loop over n points pays the key hashing once.
class SamplePattern2D {
 public:
  explicit SamplePattern2D(SampleKey key) {
    const uint64_t h = mixBits(key.value);
    shuffleSeed_ = static_cast<uint32_t>(h);
    xSeed_ = static_cast<uint32_t>(h >> 32);
    ySeed_ = static_cast<uint32_t>(mixBits(h + 1));
  }

  // The `index`-th point, in [0,1)^2. Indices 0..N-1 are stratified for any N
  // (a (0,2)-sequence, scrambled). Bit for bit the textbook form
  // (core/sampler_reference.h), with the reversals that cancel removed:
  // shuffled = reverse(w), x = reverse(LK(w')), y = reverse(LK(G(w))).
  Vec2 point(uint32_t index) const {
    const uint32_t w = laineKarrasPermutation(reverseBits32(index), shuffleSeed_);
    const uint32_t x = reverseBits32(laineKarrasPermutation(reverseBits32(w), xSeed_));
    const uint32_t y =
        reverseBits32(laineKarrasPermutation(detail::reversedSobol1OfReversed(w), ySeed_));
    return Vec2(detail::toUnitFloat(x), detail::toUnitFloat(y));
  }
  // point(first + k) for k < count, the same bits, vectorized where the CPU has AVX2.
  void points(uint32_t first, int count, Vec2* out) const;

 private:
  uint32_t shuffleSeed_, xSeed_, ySeed_;
};

// The `index`-th point of the 2D pattern named by `key`, in [0,1)^2.
inline Vec2 sample2D(SampleKey key, uint32_t index) {
  return SamplePattern2D(key).point(index);
}
// A 1D stratified value (the first Sobol dimension, scrambled).
float sample1D(SampleKey key, uint32_t index);

}  // namespace pf
