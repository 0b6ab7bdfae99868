// Tests of the sampler: determinism, stratification and QMC error.
#include "core/sampler.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace pf
