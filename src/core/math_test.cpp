#include "core/math.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "support/float_bits.h"

namespace pf {
namespace {

using pf::testing::bitsOf;

void expectSameBits(const Vec3& a, const Vec3& b, const Vec3& input) {
  EXPECT_EQ(bitsOf(a.x), bitsOf(b.x)) << input.x << " " << input.y << " " << input.z;
  EXPECT_EQ(bitsOf(a.y), bitsOf(b.y)) << input.x << " " << input.y << " " << input.z;
  EXPECT_EQ(bitsOf(a.z), bitsOf(b.z)) << input.x << " " << input.y << " " << input.z;
}

// Coordinates that test the signs of zero: +-0, denormal, tiny, ordinary and large values.
std::vector<Vec3> awkwardVectors() {
  const float values[] = {0.f,   -0.f, 1.f,   -1.f,   1e-45f, -1e-45f,
                          1e-38f, 0.3f, -2.5f, 1e30f, -1e30f};
  std::vector<Vec3> out;
  for (float x : values)
    for (float y : values)
      for (float z : values) out.emplace_back(x, y, z);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-100.f, 100.f);
  for (int i = 0; i < 10000; ++i) out.emplace_back(u(rng), u(rng), u(rng));
  return out;
}

TEST(IdentityTransforms, AreTheMatrixProductsBitForBit) {
  const Mat4 identity;
  for (const Vec3& v : awkwardVectors()) {
    expectSameBits(identityTransformPoint(v), transformPoint(identity, v), v);
    expectSameBits(identityTransformDir(v), transformDir(identity, v), v);
    expectSameBits(identityTransformDir(v), transformNormal(identity, v), v);
  }
}

TEST(IdentityTransforms, SignOfZeroAsTheProducts) {
  // The point product adds the translation row's +0; the direction product only zeros.
  EXPECT_EQ(bitsOf(identityTransformPoint(Vec3(-0.f, -0.f, -0.f)).x), bitsOf(0.f));
  EXPECT_EQ(bitsOf(identityTransformDir(Vec3(-0.f, -1.f, -2.f)).x), bitsOf(-0.f));
  EXPECT_EQ(bitsOf(identityTransformDir(Vec3(-0.f, 1.f, -2.f)).x), bitsOf(0.f));
}

TEST(CopyMatrix, CopiesEverySixteenFloats) {
  Mat4 from;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) from[i][j] = static_cast<float>(i * 4 + j) - 7.5f;
  from[2][3] = -0.f;
  Mat4 to;
  copyMatrix(from, to);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(bitsOf(to[i][j]), bitsOf(from[i][j])) << i << j;
}

}  // namespace
}  // namespace pf
