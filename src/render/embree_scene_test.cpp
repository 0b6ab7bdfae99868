// EmbreeScene: which instances are flattened, and that a flattened mesh is hit exactly as
// the same mesh instanced (instance index, distance, barycentrics, object-space normal).
#include "render/embree_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "scene/obj_loader.h"
#include "scene/primitives.h"

namespace pf {
namespace {

std::unique_ptr<Geometry> quadGeometry() {
  auto g = std::make_unique<Geometry>();
  g->mesh = makeQuad(2.f, 2.f);
  g->mesh.positions.reserve(g->mesh.positions.size() + 1);
  g->mesh.indices.reserve(g->mesh.indices.size() + 3);
  return g;
}

// Scale 2, rotate 30 degrees about X, lift to y = 1: the normal and the distance change.
Mat4 placement() {
  Mat4 s, r, t;
  s.setScale(2.f);
  r.setAxisAngle(Vec3(1.f, 0.f, 0.f), 30.f * kPi / 180.f);
  t.setTranslation(Vec3(0.f, 1.f, 0.f));
  return s * r * t;
}

TEST(EmbreeScene, FlattensASingleUseStaticMeshAndHitsItAsTheInstancedOne) {
  const auto quad = quadGeometry();
  const Vec3 origin(0.3f, 5.f, 0.2f), dir(0.f, -1.f, 0.f);

  EmbreeScene flat;
  flat.addObject(*quad);
  flat.addInstance(0, {placement()});
  flat.commit();
  EXPECT_EQ(flat.flattenedInstances(), 1);

  // The same mesh used twice stays instanced; the second copy is far away.
  EmbreeScene instanced;
  instanced.addObject(*quad);
  instanced.addInstance(0, {placement()});
  Mat4 away;
  away.setTranslation(Vec3(100.f, 0.f, 0.f));
  instanced.addInstance(0, {away});
  instanced.commit();
  EXPECT_EQ(instanced.flattenedInstances(), 0);

  RayHitRecord a, b;
  ASSERT_TRUE(flat.intersect(origin, dir, 0.f, 0.f, 0.5f, a));
  ASSERT_TRUE(instanced.intersect(origin, dir, 0.f, 0.f, 0.5f, b));
  EXPECT_EQ(a.instance, 0);
  EXPECT_EQ(b.instance, 0);
  EXPECT_EQ(a.prim, b.prim);
  EXPECT_NEAR(a.t, b.t, 1e-5f);
  EXPECT_NEAR(a.u, b.u, 1e-5f);
  EXPECT_NEAR(a.v, b.v, 1e-5f);
  // Object space: the quad's own +Y, whatever the placement.
  const Vec3 na = normalize(a.NgObject), nb = normalize(b.NgObject);
  EXPECT_NEAR(na.x, 0.f, 1e-5f);
  EXPECT_NEAR(na.y, 1.f, 1e-5f);
  EXPECT_NEAR(na.z, 0.f, 1e-5f);
  EXPECT_NEAR(dot(na, nb), 1.f, 1e-6f);
  EXPECT_TRUE(flat.occluded(origin, dir, 0.f, 0.f, 0.5f));
  EXPECT_FALSE(flat.occluded(origin, -dir, 0.f, 0.f, 0.5f));
}

TEST(EmbreeScene, KeyedMovingAndSphereInstancesStayInstanced) {
  const auto quad = quadGeometry();
  auto sphere = std::make_unique<Geometry>();
  sphere->kind = Geometry::Kind::Sphere;
  sphere->radius = 0.5f;
  const auto quad2 = quadGeometry();
  const auto quad3 = quadGeometry();
  EmbreeScene scene;
  scene.addObject(*quad);
  scene.addObject(*sphere);
  scene.addObject(*quad2);
  scene.addObject(*quad3);
  scene.addInstance(0, {Mat4()}, /*mayMove=*/true);  // keyed in the shot
  scene.addInstance(1, {Mat4()});                    // a sphere
  Mat4 later;
  later.setTranslation(Vec3(0.f, 0.1f, 0.f));
  scene.addInstance(2, {Mat4(), later});  // moves over the shutter
  scene.addInstance(3, {later});          // static, single use: flattened
  scene.commit();
  EXPECT_EQ(scene.flattenedInstances(), 1);
}

TEST(EmbreeScene, AFlattenedInstanceFollowsNewTransforms) {
  const auto quad = quadGeometry();
  EmbreeScene scene;
  scene.addObject(*quad);
  scene.addInstance(0, {Mat4()});
  scene.commit();
  const Vec3 origin(0.f, 5.f, 0.f), down(0.f, -1.f, 0.f);
  RayHitRecord hit;
  ASSERT_TRUE(scene.intersect(origin, down, 0.f, 0.f, 0.5f, hit));
  EXPECT_NEAR(hit.t, 5.f, 1e-5f);

  Mat4 up;
  up.setTranslation(Vec3(0.f, 2.f, 0.f));
  scene.setInstanceTransforms(0, {up});
  scene.commit();
  EXPECT_EQ(scene.flattenedInstances(), 1);
  ASSERT_TRUE(scene.intersect(origin, down, 0.f, 0.f, 0.5f, hit));
  EXPECT_NEAR(hit.t, 3.f, 1e-5f);
  EXPECT_EQ(hit.instance, 0);

  // Motion over the shutter on a later frame: instanced from then on, hit at time 0 and 1.
  Mat4 higher;
  higher.setTranslation(Vec3(0.f, 4.f, 0.f));
  scene.setInstanceTransforms(0, {up, higher});
  scene.commit();
  EXPECT_EQ(scene.flattenedInstances(), 0);
  ASSERT_TRUE(scene.intersect(origin, down, 0.f, 0.f, 0.f, hit));
  EXPECT_NEAR(hit.t, 3.f, 1e-4f);
  ASSERT_TRUE(scene.intersect(origin, down, 0.f, 0.f, 1.f, hit));
  EXPECT_NEAR(hit.t, 1.f, 1e-4f);
}

// The packet path answers each ray as the single-ray path does, for every batch size, with
// an instanced and a flattened mesh and rays that hit, miss, start past or stop short of it.
TEST(EmbreeScene, PacketsAnswerAsSingleRays) {
  const auto quad = quadGeometry();
  const auto shared = quadGeometry();
  EmbreeScene scene;
  scene.addObject(*quad);
  scene.addInstance(0, {placement()});
  Mat4 lower;
  lower.setTranslation(Vec3(0.f, -3.f, 0.f));
  scene.addObject(*shared);
  scene.addInstance(1, {lower});
  scene.addInstance(1, {placement() * lower});
  scene.commit();

  constexpr int kWidth = EmbreeScene::kPacketWidth;
  Vec3 origins[kWidth], dirs[kWidth];
  int hits = 0, rays = 0;
  for (int round = 0; round < 64; ++round) {
    for (int i = 0; i < kWidth; ++i) {
      const float a = 0.37f * float(round * kWidth + i);
      origins[i] = Vec3(0.8f * std::sin(a), 5.f - 0.11f * float(i), 0.8f * std::cos(1.7f * a));
      dirs[i] = normalize(Vec3(0.3f * std::cos(a), i % 3 == 0 ? 1.f : -1.f, 0.2f * std::sin(a)));
    }
    // Some stop short of the lower quads: all rays of a round, or every third (per-ray ends).
    float tfars[kWidth];
    for (int i = 0; i < kWidth; ++i)
      tfars[i] = round % 4 == 0 || (round % 4 == 1 && i % 3 == 0) ? 3.f : 0.f;
    for (int n = 0; n <= kWidth; ++n) {
      bool packet[kWidth] = {};
      scene.occludedPacket(origins, dirs, n, 0.f, tfars, 0.5f, packet);
      for (int i = 0; i < n; ++i) {
        const bool single = scene.occluded(origins[i], dirs[i], 0.f, tfars[i], 0.5f);
        EXPECT_EQ(packet[i], single) << "round " << round << ", batch of " << n << ", ray " << i;
        hits += single;
        ++rays;
      }
    }
  }
  // Both answers occur, so the comparison means something.
  EXPECT_GT(hits, rays / 10);
  EXPECT_LT(hits, rays * 9 / 10);
}

bool sameBits(float a, float b) {
  uint32_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

// Closest hits by packet are the single-ray hits to the bit (distance, barycentrics,
// triangle, instance, normal), whatever else shares the packet: the renderer traces camera
// and glossy rays in packets, and tiles and regions must not change a pixel. The bunny
// (70k triangles, instanced twice and flattened once) gives neighbouring triangles to tie.
TEST(EmbreeScene, PacketClosestHitsAreTheSingleRayHitsBitForBit) {
  auto bunny = std::make_unique<Geometry>();
  bunny->mesh = loadObj(std::string(PASSFORGE_SHARED_DIR) + "/scenes/bunny/bunny.obj");
  auto shared = std::make_unique<Geometry>();
  shared->mesh = bunny->mesh;
  EmbreeScene scene;
  Mat4 big, beside;
  big.setScale(10.f);
  beside.setTranslation(Vec3(1.5f, 0.f, 0.f));
  scene.addObject(*bunny);
  scene.addInstance(0, {big});
  scene.addObject(*shared);
  scene.addInstance(1, {big * beside});
  scene.addInstance(1, {placement() * big});
  scene.commit();
  ASSERT_EQ(scene.flattenedInstances(), 1);

  constexpr int kWidth = EmbreeScene::kPacketWidth;
  uint64_t state = 12345;
  auto uniform = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<float>(state >> 40) / static_cast<float>(1 << 24);
  };
  int hits = 0, rays = 0;
  for (int round = 0; round < 4000; ++round) {
    // A coherent bundle (camera-like) or rays from one point in all directions (glossy-like).
    Vec3 origins[kWidth], dirs[kWidth];
    const bool bundle = round % 2 == 0;
    const Vec3 from(3.f * uniform() - 1.f, 2.f * uniform(), 3.f + uniform());
    for (int i = 0; i < kWidth; ++i) {
      origins[i] = bundle ? Vec3(0.f, 1.f, 4.f) : from;
      const Vec3 target(3.f * uniform() - 1.f, 2.f * uniform() - 0.2f, 0.5f * uniform());
      dirs[i] = normalize(target - origins[i]);
    }
    const int n = 1 + round % kWidth;
    const float tfar = round % 7 == 0 ? 3.5f : 0.f;
    RayHitRecord packet[kWidth];
    bool hit[kWidth] = {};
    float times[kWidth];
    std::fill_n(times, kWidth, 0.5f);
    scene.intersectPacket(origins, dirs, times, n, 0.f, tfar, packet, hit);
    for (int i = 0; i < n; ++i) {
      RayHitRecord single;
      const bool singleHit = scene.intersect(origins[i], dirs[i], 0.f, tfar, 0.5f, single);
      ASSERT_EQ(hit[i], singleHit) << "round " << round << ", ray " << i;
      ++rays;
      if (!singleHit) continue;
      ++hits;
      const RayHitRecord& p = packet[i];
      ASSERT_TRUE(sameBits(p.t, single.t) && sameBits(p.u, single.u) && sameBits(p.v, single.v) &&
                  p.prim == single.prim && p.instance == single.instance &&
                  sameBits(p.NgObject.x, single.NgObject.x) &&
                  sameBits(p.NgObject.y, single.NgObject.y) &&
                  sameBits(p.NgObject.z, single.NgObject.z))
          << "round " << round << ", ray " << i << ": t " << p.t << " vs " << single.t;
    }
  }
  EXPECT_GT(hits, rays / 4);
  EXPECT_LT(hits, rays * 3 / 4);
}

}  // namespace
}  // namespace pf
