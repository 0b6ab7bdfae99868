// The in-memory lat-long lookup on a small synthetic image with known texels: texel
// centers return the texel, midpoints the average, the seam wraps, the poles clamp.
#include "render/latlong_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "render/latlong_environment.h"
#include "shaders/testing/mock_scene.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

constexpr int kW = 8, kH = 4;

// Texel (x, y) holds R = x + 10 y, G = 100 + x, B = y: every texel differs.
Color texel(int x, int y) {
  return Color(float(x + 10 * y), float(100 + x), float(y), 1.f);
}

std::shared_ptr<const RgbImage> syntheticImage() {
  auto image = std::make_shared<RgbImage>();
  image->width = kW;
  image->height = kH;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Color c = texel(x, y);
      image->rgb.insert(image->rgb.end(), {c.r, c.g, c.b});
    }
  return image;
}

Vec2 center(float x, float y) {
  return Vec2((x + 0.5f) / kW, (y + 0.5f) / kH);
}

void expectColor(Color got, Color want, float tol = 1e-5f) {
  EXPECT_NEAR(got.r, want.r, tol);
  EXPECT_NEAR(got.g, want.g, tol);
  EXPECT_NEAR(got.b, want.b, tol);
  EXPECT_EQ(got.a, 1.f);
}

Color mean(Color a, Color b) {
  return Color((a.r + b.r) / 2, (a.g + b.g) / 2, (a.b + b.b) / 2, 1.f);
}

TEST(LatLongMap, TexelCentersReturnTheTexel) {
  LatLongMap map(syntheticImage());
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) expectColor(map.bilinear(center(x, y)), texel(x, y));
}

TEST(LatLongMap, MidwayIsTheAverage) {
  LatLongMap map(syntheticImage());
  expectColor(map.bilinear(center(2.5f, 1)), mean(texel(2, 1), texel(3, 1)));
  expectColor(map.bilinear(center(5, 1.5f)), mean(texel(5, 1), texel(5, 2)));
  expectColor(map.bilinear(center(3.5f, 1.5f)),
              mean(mean(texel(3, 1), texel(4, 1)), mean(texel(3, 2), texel(4, 2))));
  // A quarter of the way: weights 3/4 and 1/4.
  Color q = map.bilinear(center(6.25f, 2));
  EXPECT_NEAR(q.r, 0.75f * texel(6, 2).r + 0.25f * texel(7, 2).r, 1e-5f);
}

TEST(LatLongMap, TheSeamWraps) {
  LatLongMap map(syntheticImage());
  // s = 0 and s = 1 lie midway between the last column and the first.
  expectColor(map.bilinear(Vec2(0.f, center(0, 2).y)), mean(texel(kW - 1, 2), texel(0, 2)));
  expectColor(map.bilinear(Vec2(1.f, center(0, 2).y)), mean(texel(kW - 1, 2), texel(0, 2)));
  expectColor(map.bilinear(Vec2(std::nextafter(1.f, 0.f), center(0, 2).y)),
              mean(texel(kW - 1, 2), texel(0, 2)), 1e-4f);
  // A quarter texel left of s = 0: 3/4 of the last column.
  Color c = map.bilinear(Vec2(-0.25f / kW, center(0, 1).y));
  EXPECT_NEAR(c.g, 0.75f * texel(kW - 1, 1).g + 0.25f * texel(0, 1).g, 1e-4f);
  // Whole turns do not matter.
  expectColor(map.bilinear(center(3, 1) + Vec2(1.f, 0.f)), texel(3, 1), 1e-4f);
  expectColor(map.bilinear(center(3, 1) - Vec2(2.f, 0.f)), texel(3, 1), 1e-4f);
}

TEST(LatLongMap, ThePolesClamp) {
  LatLongMap map(syntheticImage());
  // Within half a texel of the top (t < 0.5 / height) only the top row is read, never
  // the bottom row: t clamps rather than wraps.
  for (float t : {0.f, 0.25f / kH, 0.5f / kH, -0.3f}) {
    expectColor(map.bilinear(Vec2(center(4, 0).x, t)), texel(4, 0));
    expectColor(map.bilinear(Vec2(center(4, 0).x, 1.f - t)), texel(4, kH - 1));
  }
  // Clamped in t, still blended and wrapped in s.
  expectColor(map.bilinear(Vec2(0.f, 0.f)), mean(texel(kW - 1, 0), texel(0, 0)));
}

TEST(LatLongMap, NonFiniteCoordinatesAreBlackAndBadImagesAreRefused) {
  LatLongMap map(syntheticImage());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  expectColor(map.bilinear(Vec2(nan, 0.5f)), Color(0, 0, 0, 1));
  expectColor(map.bilinear(Vec2(0.5f, nan)), Color(0, 0, 0, 1));
  expectColor(map.bilinear(Vec2(inf, 0.5f)), Color(0, 0, 0, 1));
  // Huge but finite s: some texel blend, in range (no crash under the sanitizers).
  Color big = map.bilinear(Vec2(3e9f, 0.5f));
  EXPECT_TRUE(std::isfinite(big.r));
  auto bad = std::make_shared<RgbImage>();
  bad->width = 4;
  bad->height = 2;
  bad->rgb.resize(4 * 2 * 3 - 1);
  EXPECT_THROW(LatLongMap{bad}, RuntimeError);
  EXPECT_THROW(LatLongMap{std::make_shared<RgbImage>()}, RuntimeError);
  EXPECT_THROW(LatLongMap{nullptr}, RuntimeError);
}

// Through the shader: a direction at a texel center returns that texel (times the
// intensity); the mapping direction -> (s, t) is latLongCoordinates.
TEST(LatLongMap, EnvironmentShaderLooksUpAlongTheDirection) {
  auto env = makeLatLongEnvironment(syntheticImage(), 2.f, 0.f);
  testing::MockScene scene;
  auto direction = [](Vec2 st) {
    const float theta = st.y * kPi, phi = (st.x - 0.5f) * 2.f * kPi;
    return Vec3(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
  };
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      ShadingContext ctx(scene, SampleKey{1}, 0);
      ctx.hit.I = direction(center(x, y));
      const Color t = texel(x, y);
      expectColor(env->eval(ctx), Color(2 * t.r, 2 * t.g, 2 * t.b, 1.f), 1e-3f);
    }
  // At the pole (s is arbitrary there) only the top row is read: B = 0 and R = G - 100.
  ShadingContext up(scene, SampleKey{1}, 0);
  up.hit.I = Vec3(0, 1, 0);
  const Color pole = env->eval(up);
  EXPECT_EQ(pole.b, 0.f);
  EXPECT_NEAR(pole.r, pole.g - 200.f, 1e-3f);
}

}  // namespace
}  // namespace pf
