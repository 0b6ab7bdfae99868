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

// The `index`-th point of the 2D pattern named by `key`, in [0,1)^2. Indices
// 0..N-1 of one key are stratified for any N (a (0,2)-sequence, scrambled).
Vec2 sample2D(SampleKey key, uint32_t index);
// A 1D stratified value (the first Sobol dimension, scrambled).
float sample1D(SampleKey key, uint32_t index);

// Building blocks, exposed for tests.
uint32_t reverseBits32(uint32_t v);
uint32_t sobolDimension1(uint32_t index);
uint32_t nestedUniformScramble(uint32_t x, uint32_t seed);

}  // namespace pf
