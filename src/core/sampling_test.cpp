// The batch cosine warp against the one-point form, to the bit.
#include "core/sampling.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace pf
