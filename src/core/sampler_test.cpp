// Tests of the sampler: determinism, stratification and QMC error.
#include "core/sampler.h"
#include "core/sampler_reference.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include <algorithm>
#include <set>
#include <vector>

namespace pf {
namespace {

TEST(Sampler, SameKeyAndIndexGiveSameBits) {
  SampleKey k = SampleKey::forPixel(17, 42).with(SamplePurpose::Occlusion).with(3);
  for (uint32_t i = 0; i < 64; ++i) {
    Vec2 a = sample2D(k, i), b = sample2D(k, i);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
  }
}

TEST(Sampler, PointsLieInUnitSquare) {
  SampleKey k = SampleKey::forPixel(1, 2);
  for (uint32_t i = 0; i < 4096; ++i) {
    Vec2 p = sample2D(k, i);
    ASSERT_GE(p.x, 0.f);
    ASSERT_LT(p.x, 1.f);
    ASSERT_GE(p.y, 0.f);
    ASSERT_LT(p.y, 1.f);
  }
}

// A (0,2)-sequence: the first 2^m points put exactly one point in each
// elementary interval of area 2^-m (checked for all aspect ratios), which
// Owen scrambling and index shuffling preserve.
TEST(Sampler, FirstPowerOfTwoPointsAreStratified) {
  for (int m : {2, 4, 6, 8}) {
    uint32_t n = 1u << m;
    SampleKey k = SampleKey::forPixel(5, 9).with(m);
    std::vector<Vec2> pts;
    for (uint32_t i = 0; i < n; ++i) pts.push_back(sample2D(k, i));
    for (int xb = 0; xb <= m; ++xb) {
      int yb = m - xb;
      std::set<std::pair<int, int>> cells;
      for (const Vec2& p : pts)
        cells.insert({static_cast<int>(p.x * (1 << xb)), static_cast<int>(p.y * (1 << yb))});
      EXPECT_EQ(cells.size(), n) << "m=" << m << " xbits=" << xb;
    }
  }
}

TEST(Sampler, DifferentKeysDecorrelate) {
  SampleKey a = SampleKey::forPixel(3, 3), b = SampleKey::forPixel(3, 4);
  int same = 0;
  for (uint32_t i = 0; i < 256; ++i) same += sample2D(a, i).x == sample2D(b, i).x;
  EXPECT_LT(same, 3);
}

TEST(Sampler, SobolDimension1KnownValues) {
  // Second Sobol dimension in binary (not Gray-code) index order:
  // v1 = 1/2, v2 = 3/4, v3 = 5/8; x(i) = XOR of v_k over the set bits of i.
  const double expected[] = {0.0, 0.5, 0.75, 0.25, 0.625, 0.125};
  for (uint32_t i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(sobolDimension1(i) * 0x1p-32, expected[i]) << i;
}

TEST(Sampler, MeanConvergesToHalf) {
  SampleKey k = SampleKey::forPixel(100, 7);
  double sx = 0, sy = 0;
  const int n = 1024;
  for (int i = 0; i < n; ++i) {
    Vec2 p = sample2D(k, i);
    sx += p.x;
    sy += p.y;
  }
  // Stratified: error well below the 1/sqrt(12 n) ~ 0.009 of random sampling.
  EXPECT_NEAR(sx / n, 0.5, 2e-3);
  EXPECT_NEAR(sy / n, 0.5, 2e-3);
}

// The fast form (reversals that cancel removed, the second dimension by byte tables) is the
// textbook form bit for bit: every image and reference depends on these bits.
TEST(Sampler, FastFormEqualsTextbookFormBitForBit) {
  uint64_t mismatches2D = 0, mismatches1D = 0, checked = 0;
  for (uint32_t k = 0; k < 512; ++k) {
    const SampleKey key = SampleKey::forPixel(static_cast<int>(k * 7919u % 1920u),
                                              static_cast<int>(k * 104729u % 1080u))
                              .with(static_cast<SamplePurpose>(1 + k % 9))
                              .with(k);
    // Small indices (every shader's first points), then spread over all 32 bits.
    for (uint32_t i = 0; i < 2048; ++i) {
      const uint32_t index = i < 1024 ? i : i * 2654435761u;
      const Vec2 fast = sample2D(key, index);
      const Vec2 ref = reference::sample2D(key.value, index);
      mismatches2D += fast.x != ref.x || fast.y != ref.y;
      mismatches1D += sample1D(key, index) != reference::sample1D(key.value, index);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 512u * 2048u);
  EXPECT_EQ(mismatches2D, 0u);
  EXPECT_EQ(mismatches1D, 0u);
}

TEST(Sampler, BuildingBlocksEqualTextbookForms) {
  for (uint32_t i = 0; i < 100000; ++i) {
    const uint32_t v = i * 2246822519u + 3266489917u;
    ASSERT_EQ(reverseBits32(v), reference::reverseBits32(v)) << v;
    ASSERT_EQ(sobolDimension1(v), reference::sobolDimension1(v)) << v;
    ASSERT_EQ(nestedUniformScramble(v, i), reference::nestedUniformScramble(v, i)) << v;
  }
}

TEST(Sampler, PatternObjectEqualsPerCallForm) {
  const SampleKey key = SampleKey::forPixel(640, 360).with(SamplePurpose::Glossy).with(12);
  const SamplePattern2D pattern(key);
  for (uint32_t i = 0; i < 256; ++i) {
    EXPECT_EQ(pattern.point(i).x, sample2D(key, i).x);
    EXPECT_EQ(pattern.point(i).y, sample2D(key, i).y);
  }
}

TEST(Sampler, PointsInOneCallEqualPointByPointBitForBit) {
  size_t differ = 0, compared = 0;
  for (uint64_t key : {0ull, 1ull, 0x9e3779b97f4a7c15ull, 0xdeadbeefcafef00dull}) {
    const SamplePattern2D pattern(SampleKey{key});
    std::vector<Vec2> batch(1u << 18);
    // Calls of every length up to 41 and starts across the index range.
    for (uint32_t first = 0, len = 1; first < batch.size(); first += len, len = len % 41 + 1)
      pattern.points(0xfff00000u + first,
                     static_cast<int>(std::min<size_t>(len, batch.size() - first)), &batch[first]);
    for (uint32_t i = 0; i < batch.size(); ++i, ++compared) {
      const Vec2 one = pattern.point(0xfff00000u + i);
      differ += std::memcmp(&one, &batch[i], sizeof(Vec2)) != 0;
    }
  }
  EXPECT_EQ(differ, 0u) << "of " << compared;
}

}  // namespace
}  // namespace pf
