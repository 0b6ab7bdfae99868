// Keyframe curves: each interpolation, holds outside the keys, C1 smoothness, and
// transforms per part with shortest-arc rotations.
#include "core/keyframe_curve.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pf {
namespace {

std::vector<Key> scalarKeys(std::initializer_list<std::pair<double, double>> keys) {
  std::vector<Key> out;
  for (const auto& [frame, value] : keys) out.push_back({frame, {value}});
  return out;
}

double at(const std::vector<Key>& keys, Interpolation mode, double frame) {
  return evaluateCurve(keys, mode, frame).at(0);
}

TEST(KeyframeCurve, LinearStepAndSmoothPassThroughTheKeys) {
  const auto keys = scalarKeys({{1001, 2.0}, {1011, 6.0}, {1031, -4.0}});
  for (Interpolation mode : {Interpolation::Linear, Interpolation::Step, Interpolation::Smooth}) {
    EXPECT_DOUBLE_EQ(at(keys, mode, 1001), 2.0);
    EXPECT_DOUBLE_EQ(at(keys, mode, 1011), 6.0);
    EXPECT_DOUBLE_EQ(at(keys, mode, 1031), -4.0);
  }
  EXPECT_DOUBLE_EQ(at(keys, Interpolation::Linear, 1006), 4.0);
  EXPECT_DOUBLE_EQ(at(keys, Interpolation::Linear, 1021), 1.0);
  EXPECT_DOUBLE_EQ(at(keys, Interpolation::Step, 1010.99), 2.0);
  EXPECT_DOUBLE_EQ(at(keys, Interpolation::Step, 1030), 6.0);
}

TEST(KeyframeCurve, ValuesHoldBeforeTheFirstAndAfterTheLastKey) {
  const auto keys = scalarKeys({{10, 1.0}, {20, 3.0}});
  for (Interpolation mode : {Interpolation::Linear, Interpolation::Step, Interpolation::Smooth}) {
    EXPECT_DOUBLE_EQ(at(keys, mode, -100), 1.0);
    EXPECT_DOUBLE_EQ(at(keys, mode, 9.5), 1.0);
    EXPECT_DOUBLE_EQ(at(keys, mode, 20.5), 3.0);
    EXPECT_DOUBLE_EQ(at(keys, mode, 1e6), 3.0);
  }
  EXPECT_DOUBLE_EQ(at(scalarKeys({{5, 7.0}}), Interpolation::Smooth, 100), 7.0);
}

TEST(KeyframeCurve, SmoothIsContinuousInItsSlopeAtInnerKeys) {
  // Uneven spacing: the tangent at 1011 is the slope between its neighbours, (-4-2)/30.
  const auto keys = scalarKeys({{1001, 2.0}, {1011, 6.0}, {1031, -4.0}});
  const double h = 1e-5;
  const double left =
      (at(keys, Interpolation::Smooth, 1011) - at(keys, Interpolation::Smooth, 1011 - h)) / h;
  const double right =
      (at(keys, Interpolation::Smooth, 1011 + h) - at(keys, Interpolation::Smooth, 1011)) / h;
  EXPECT_NEAR(left, -0.2, 1e-4);
  EXPECT_NEAR(right, -0.2, 1e-4);
  // A straight line of keys stays straight.
  const auto line = scalarKeys({{0, 0.0}, {1, 1.0}, {3, 3.0}, {4, 4.0}});
  for (double f : {0.25, 1.5, 2.9, 3.5}) EXPECT_NEAR(at(line, Interpolation::Smooth, f), f, 1e-12);
}

TEST(KeyframeCurve, ComponentsInterpolateIndependently) {
  std::vector<Key> keys{{0, {0.0, 10.0, -1.0}}, {4, {4.0, 2.0, -1.0}}};
  std::vector<double> v = evaluateCurve(keys, Interpolation::Linear, 1);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v[0], 1.0);
  EXPECT_DOUBLE_EQ(v[1], 8.0);
  EXPECT_DOUBLE_EQ(v[2], -1.0);
}

Mat4 srt(Vec3 scale, Vec3 axis, float degrees, Vec3 translate) {
  TransformParts p;
  p.scale = scale;
  p.rotation.setAxisAngle(normalize(axis), degrees * kPi / 180.f);
  p.translate = translate;
  return composeTransform(p);
}

TEST(TransformParts, DecomposeGivesBackTheParts) {
  const Mat4 m = srt(Vec3(2, 3, 0.5f), Vec3(1, 2, 3), 70.f, Vec3(4, -5, 6));
  std::optional<TransformParts> p = decomposeTransform(m);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->scale.x, 2.f, 1e-5f);
  EXPECT_NEAR(p->scale.y, 3.f, 1e-5f);
  EXPECT_NEAR(p->scale.z, 0.5f, 1e-5f);
  EXPECT_NEAR(p->translate.y, -5.f, 1e-6f);
  const Mat4 back = composeTransform(*p);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(back[r][c], m[r][c], 1e-5f) << r << "," << c;
}

TEST(TransformParts, ShearAndProjectionDoNotDecompose) {
  Mat4 shear;
  shear[0][1] = 0.5f;
  EXPECT_FALSE(decomposeTransform(shear));
  Mat4 projective;
  projective[0][3] = 0.1f;
  EXPECT_FALSE(decomposeTransform(projective));
  Mat4 singular;
  singular[2][2] = 0.f;
  EXPECT_FALSE(decomposeTransform(singular));
}

TEST(TransformParts, LinearRotationIsAShortestArcSlerp) {
  // 350 degrees about Y is -10: halfway is -5 degrees, not 175.
  TransformParts a, b;
  a.rotation.setAxisAngle(Vec3(0, 1, 0), 0.f);
  b.rotation.setAxisAngle(Vec3(0, 1, 0), 350.f * kPi / 180.f);
  const TransformParts mid = evaluateTransformCurve({0, 2}, {a, b}, Interpolation::Linear, 1);
  const Vec3 x = transformDir(mid.rotation.toMatrix44(), Vec3(1, 0, 0));
  // Rotating +X by -5 degrees about +Y (row vectors, right-handed) gives (cos 5, 0, sin 5).
  EXPECT_NEAR(x.x, std::cos(5.f * kPi / 180.f), 1e-5f);
  EXPECT_NEAR(std::fabs(x.z), std::sin(5.f * kPi / 180.f), 1e-5f);
  // A quarter of the way on a 90-degree turn: 22.5 degrees, constant angular speed.
  b.rotation.setAxisAngle(Vec3(0, 0, 1), kPi / 2);
  a.translate = Vec3(0, 0, 0);
  b.translate = Vec3(4, 0, 0);
  const TransformParts q = evaluateTransformCurve({0, 4}, {a, b}, Interpolation::Linear, 1);
  EXPECT_NEAR(q.rotation.angle(), kPi / 8, 1e-5f);
  EXPECT_NEAR(q.translate.x, 1.f, 1e-6f);
}

TEST(TransformParts, StepHoldsAndSmoothStaysUnitLength) {
  TransformParts a, b, c;
  b.rotation.setAxisAngle(Vec3(0, 1, 0), 1.f);
  c.rotation.setAxisAngle(Vec3(1, 0, 0), 2.f);
  b.scale = Vec3(2.f);
  const TransformParts held =
      evaluateTransformCurve({0, 1, 2}, {a, b, c}, Interpolation::Step, 1.7);
  EXPECT_NEAR(held.rotation.angle(), 1.f, 1e-6f);
  EXPECT_EQ(held.scale, Vec3(2.f));
  for (double f : {0.3, 0.9, 1.4, 1.99}) {
    const TransformParts s = evaluateTransformCurve({0, 1, 2}, {a, b, c}, Interpolation::Smooth, f);
    EXPECT_NEAR(s.rotation.length(), 1.f, 1e-5f) << f;
  }
}

}  // namespace
}  // namespace pf
