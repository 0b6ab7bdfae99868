// Owen-scrambled Sobol points keyed by pixel, sample, depth and node.
#include "core/sampler.h"

#include <array>
#include <bit>

namespace pf {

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

namespace {

// Integer work on eight points at once: AVX2 has the 32-bit multiplies and byte shuffles
// that SSE2 lacks. The loop (and point()) inlines into each, compiled for its
// target.
// Integer arithmetic and the uint-to-float rounding are exact: both give the same bits.
inline void pointsLoop(const SamplePattern2D& pattern, uint32_t first, int count, Vec2* out) {
  for (int k = 0; k < count; ++k) out[k] = pattern.point(first + static_cast<uint32_t>(k));
}

__attribute__((target("avx2"))) void pointsWithAvx2(const SamplePattern2D& pattern, uint32_t first,
                                                    int count, Vec2* out) {
  pointsLoop(pattern, first, count, out);
}

void pointsBaseline(const SamplePattern2D& pattern, uint32_t first, int count, Vec2* out) {
  pointsLoop(pattern, first, count, out);
}

}  // namespace

void SamplePattern2D::points(uint32_t first, int count, Vec2* out) const {
  static const bool hasAvx2 = __builtin_cpu_supports("avx2");  // asked once
  (hasAvx2 ? pointsWithAvx2 : pointsBaseline)(*this, first, count, out);
}

float sample1D(SampleKey key, uint32_t index) {
  const uint64_t h = mixBits(key.value ^ 0x51ed270b27e1f3a5ull);
  // nestedUniformScramble(reverse(shuffled)) = reverse(LK(shuffled)): two reversals cancel.
  const uint32_t w = laineKarrasPermutation(reverseBits32(index), static_cast<uint32_t>(h));
  return detail::toUnitFloat(
      reverseBits32(laineKarrasPermutation(reverseBits32(w), static_cast<uint32_t>(h >> 32))));
}

}  // namespace pf
