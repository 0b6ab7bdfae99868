// RenderScene::traceBatch against trace() one ray at a time: the same hits, distances and
// shaded colors to the bit, the same ray counts, and the environment past the trace depth.
#include <gtest/gtest.h>

#include <cstring>

#include "render/scene_builder.h"
#include "support/test_shaders.h"

namespace pf {
namespace {

bool sameBits(const Color& a, const Color& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

uint64_t total(const RayCounts& counts) {
  uint64_t n = 0;
  for (uint64_t c : counts) n += c;
  return n;
}

// A point on the floor of the Cornell box, seen from the camera, and 16 directions around
// its mirror direction: some hit the walls, the others leave through the open front.
struct FloorPoint {
  BuiltScene built = buildScene(testing::cornellTestScene(32, 32, 1), testing::testShaders());
  SurfacePoint point;
  std::vector<Vec3> dirs;
  std::vector<uint64_t> ids;

  FloorPoint() {
    const RenderScene& scene = *built.scene;
    const CameraRay ray = scene.camera().generate(16.f, 28.f);
    EXPECT_TRUE(
        scene.intersect(ray.origin, ray.direction, 0.f, 0.f, 0.5f, RayKind::Camera, point));
    const Vec3 mirror = reflect(point.I, point.N);
    Vec3 u, v;
    orthonormalBasis(mirror, u, v);
    for (int i = 0; i < SceneServices::kTraceBatch; ++i) {
      const float a = 0.4f * static_cast<float>(i), r = 0.05f * static_cast<float>(i);
      dirs.push_back(normalize(mirror + r * std::cos(a) * u + r * std::sin(a) * v));
      ids.push_back(1000 + static_cast<uint64_t>(i));
    }
  }
};

void expectBatchEqualsSingles(RayKind kind, int reflectionDepth) {
  FloorPoint f;
  const RenderScene& scene = *f.built.scene;
  ShadingContext ctx(scene, SampleKey::forPixel(16, 28), 0, f.point);
  ctx.reflectionDepth = reflectionDepth;
  const int n = static_cast<int>(f.dirs.size());

  const uint64_t before = total(scene.rayCounts());
  std::vector<TraceResult> singles;
  for (int i = 0; i < n; ++i) singles.push_back(scene.trace(ctx, f.dirs[i], kind, 0.f, f.ids[i]));
  const uint64_t singleRays = total(scene.rayCounts()) - before;

  TraceResult batch[SceneServices::kTraceBatch];
  scene.traceBatch(ctx, f.dirs.data(), n, kind, 0.f, f.ids.data(), batch);
  const uint64_t batchRays = total(scene.rayCounts()) - before - singleRays;

  EXPECT_EQ(batchRays, singleRays);
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(batch[i].hit, singles[i].hit) << i;
    EXPECT_EQ(batch[i].distance, singles[i].distance) << i;
    EXPECT_TRUE(sameBits(batch[i].color, singles[i].color)) << i;
    hits += singles[i].hit ? 1 : 0;
  }
  if (reflectionDepth < scene.maxReflectionDepth()) {
    EXPECT_GE(hits, 4);  // the walls
    EXPECT_LT(hits, n);  // and the open front
  } else {
    EXPECT_EQ(hits, 0);  // past the trace depth: the environment, no rays
    EXPECT_EQ(singleRays, 0u);
  }
}

TEST(TraceBatch, ReflectionPacketEqualsSingleRaysToTheBit) {
  expectBatchEqualsSingles(RayKind::Reflection, 0);
}

TEST(TraceBatch, RefractionRaysEqualSingleRaysToTheBit) {
  expectBatchEqualsSingles(RayKind::Refraction, 0);
}

TEST(TraceBatch, PastTheTraceDepthEveryRayGetsTheEnvironment) {
  FloorPoint f;
  expectBatchEqualsSingles(RayKind::Reflection, f.built.scene->maxReflectionDepth());
}

TEST(TraceBatch, OneRayIsTracedAlone) {
  FloorPoint f;
  const RenderScene& scene = *f.built.scene;
  ShadingContext ctx(scene, SampleKey::forPixel(16, 28), 0, f.point);
  TraceResult one;
  scene.traceBatch(ctx, f.dirs.data(), 1, RayKind::Reflection, 0.f, f.ids.data(), &one);
  const TraceResult single = scene.trace(ctx, f.dirs[0], RayKind::Reflection, 0.f, f.ids[0]);
  EXPECT_EQ(one.hit, single.hit);
  EXPECT_EQ(one.distance, single.distance);
  EXPECT_TRUE(sameBits(one.color, single.color));
}

}  // namespace
}  // namespace pf
