// The batch cosine warp against the one-point form, to the bit.
#include "core/sampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace pf {
namespace {

TEST(Sampling, CosineHemisphereBatchEqualsTheOnePointFormBitForBit) {
  std::vector<Vec2> u;
  // The centre, the corners, the diagonals and axes (where the map switches branch).
  for (float x : {0.f, 0.25f, 0.5f, 0.75f, 1.f, 0.4999999f, 0.5000001f})
    for (float y : {0.f, 0.25f, 0.5f, 0.75f, 1.f, 0.4999999f, 0.5000001f}) u.emplace_back(x, y);
  std::mt19937 random(3);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  while (u.size() < (1u << 20)) u.emplace_back(unit(random), unit(random));
  std::vector<Vec3> batch(u.size());
  // Batches of every length up to 37, so that each loop's tail is covered.
  for (size_t first = 0, len = 1; first < u.size(); first += len, len = len % 37 + 1)
    cosineHemisphereBatch(&u[first], static_cast<int>(std::min(len, u.size() - first)),
                          &batch[first]);
  size_t differ = 0;
  for (size_t i = 0; i < u.size(); ++i) {
    const Vec3 one = cosineHemisphere(u[i]);
    differ += std::memcmp(&one, &batch[i], sizeof(Vec3)) != 0;
  }
  EXPECT_EQ(differ, 0u) << "of " << u.size();
  EXPECT_EQ(batch[2 * 7 + 2].z, 1.f);  // (0.5, 0.5): straight up
}

// The polynomial sine and cosine against libm's, through the concentric map's textbook form.
TEST(Sampling, ConcentricDiscAgreesWithTheTextbookFormToAFewUlps) {
  std::mt19937 random(5);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  float worst = 0.f;
  for (int i = 0; i < 1 << 20; ++i) {
    const Vec2 u(unit(random), unit(random));
    const float ox = 2.f * u.x - 1.f, oy = 2.f * u.y - 1.f;
    if (ox == 0.f && oy == 0.f) continue;
    const bool xMajor = std::abs(ox) > std::abs(oy);
    const float r = xMajor ? ox : oy;
    const float theta = xMajor ? (kPi / 4.f) * (oy / ox) : kPi / 2.f - (kPi / 4.f) * (ox / oy);
    const Vec2 d = concentricDisc(u);
    worst =
        std::max({worst, std::abs(d.x - r * std::cos(theta)), std::abs(d.y - r * std::sin(theta))});
  }
  EXPECT_LT(worst, 4e-7f);  // a few float ulps of a unit vector (1 ulp at 1 is 1.2e-7)
  EXPECT_EQ(concentricDisc(Vec2(0.5f, 0.5f)), Vec2(0.f, 0.f));
  EXPECT_EQ(concentricDisc(Vec2(1.f, 0.5f)), Vec2(1.f, 0.f));
}

}  // namespace
}  // namespace pf
