// The shared glossy pieces: the anisotropy frame and its fallbacks, the disc
// offsets, Snell refraction and the spectrum lookup.
#include "shaders/glossy_sampling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "shaders/testing/mock_scene.h"

namespace pf {
namespace {

void expectVecNear(const Vec3& a, const Vec3& b, const char* what) {
  EXPECT_NEAR(a.x, b.x, 1e-5f) << what;
  EXPECT_NEAR(a.y, b.y, 1e-5f) << what;
  EXPECT_NEAR(a.z, b.z, 1e-5f) << what;
}

TEST(GlossyFrame, AnisotropicAxesAndTheirFallbacks) {
  SurfacePoint hit = testing::facingHit();  // N = +Z
  Mat4 objectToWorld;
  objectToWorld.setAxisAngle(Vec3(0, 0, 1), kPi / 2);  // object X -> world Y, object Y -> -X
  hit.objectToWorld = objectToWorld;
  hit.instance = 0;  // on an instance: its axes are the last fallback
  hit.dPdu = Vec3(0, 2, 0.5f);

  // u_axis given (made tangent), v = cross(N, u).
  TangentFrame f = glossyFrame(hit, true, Vec3(1, 0, 1), Vec3(0));
  expectVecNear(f.u, Vec3(1, 0, 0), "u from u_axis");
  expectVecNear(f.v, Vec3(0, 1, 0), "v = N x u");
  // v_axis given.
  f = glossyFrame(hit, true, Vec3(1, 0, 0), Vec3(1, 1, 0));
  expectVecNear(f.v, normalize(Vec3(1, 1, 0)), "v from v_axis");
  // No u_axis: dP/du.
  f = glossyFrame(hit, true, Vec3(0), Vec3(0));
  expectVecNear(f.u, Vec3(0, 1, 0), "u from dP/du");
  // No dP/du: the object's Z axis, here along N, so its Y axis (world -X).
  hit.dPdu = Vec3(0);
  f = glossyFrame(hit, true, Vec3(0), Vec3(0));
  expectVecNear(f.u, Vec3(-1, 0, 0), "u from object Y");
  // Tilted normal: the object's Z axis made tangent.
  hit.N = normalize(Vec3(1, 0, 1));
  f = glossyFrame(hit, true, Vec3(0), Vec3(0));
  expectVecNear(f.u, normalize(Vec3(-1, 0, 1)), "u from object Z");
  EXPECT_NEAR(dot(f.u, hit.N), 0.f, 1e-6f);
  // Isotropic: any orthonormal tangents.
  f = glossyFrame(hit, false, Vec3(1, 0, 0), Vec3(0));
  EXPECT_NEAR(dot(f.u, hit.N), 0.f, 1e-6f);
  EXPECT_NEAR(dot(f.v, hit.N), 0.f, 1e-6f);
  EXPECT_NEAR(dot(f.u, f.v), 0.f, 1e-6f);
}

TEST(GlossySampling, DiscOffsetsAndSampleCounts) {
  Vec2 o = glossyDiscOffset(Vec2(0.25f, 0.64f));  // angle pi/2, radius 0.8
  EXPECT_NEAR(o.x, 0.8f, 1e-6f);
  EXPECT_NEAR(o.y, 0.f, 1e-6f);
  testing::MockScene scene;
  ShadingContext ctx(scene, SampleKey{1}, 0);
  GlossySampling s = glossySampling(ctx, 0, 0.5f, 0.5f);
  EXPECT_TRUE(s.mirror);
  EXPECT_EQ(s.count, 1);
  EXPECT_EQ(s.uSpread, 0.f);
  EXPECT_EQ(glossySampling(ctx, 16, 0.5f, 0.5f).count, 16);
  ctx.insideGlossySamples = true;
  s = glossySampling(ctx, 16, 0.5f, 0.2f);
  EXPECT_EQ(s.count, 1);
  EXPECT_FALSE(s.mirror);
  EXPECT_EQ(s.vSpread, 0.2f);
}

TEST(GlossySampling, SnellRefractionAndTotalInternalReflection) {
  const Vec3 n(0, 0, 1);
  const float a = 40.f * kPi / 180.f;
  const Vec3 I(std::sin(a), 0, -std::cos(a));
  Vec3 d;
  ASSERT_TRUE(refractDirection(I, n, 1.f / 1.5f, d));
  EXPECT_NEAR(d.x, std::sin(a) / 1.5f, 1e-6f);  // sin(out) = sin(in) / ior
  EXPECT_LT(d.z, 0.f);
  EXPECT_NEAR(length(d), 1.f, 1e-6f);
  ASSERT_TRUE(refractDirection(I, n, 1.f, d));
  expectVecNear(d, I, "eta 1");
  EXPECT_FALSE(refractDirection(I, n, 1.6f, d));  // 1.6 sin 40 > 1
}

TEST(GlossySampling, SpectrumInterpolatesAndDefaultsToTheRainbow) {
  std::vector<Color> rainbow = defaultGlossySpectrum();
  ASSERT_EQ(rainbow.size(), 6u);
  Color mid = spectrumColor(rainbow, 0.5f);  // between white and (0.5, 1, 1)
  EXPECT_FLOAT_EQ(mid.r, 0.75f);
  EXPECT_FLOAT_EQ(mid.g, 1.f);
  Color first = spectrumColor(rainbow, 0.f), last = spectrumColor(rainbow, 1.f);
  EXPECT_EQ(first.g, 0.f);  // red
  EXPECT_EQ(last.g, 0.f);   // magenta
  EXPECT_EQ(last.b, 1.f);
  Color tint = dispersionTint({Color(0, 0, 1), Color(0, 0, 1)}, 0.5f, Vec2(0.3f, 0.2f));
  EXPECT_FLOAT_EQ(tint.r, 0.5f);
  EXPECT_FLOAT_EQ(tint.b, 1.f);
  EXPECT_FLOAT_EQ(glossyDistanceFade(1.f, 2.f, 0.f), 0.25f);  // falloff <= 0 means 2
  EXPECT_FLOAT_EQ(glossyEdgeWeight(-1.f, 5.f, 0.2f, 1.f), 0.2f);
  EXPECT_FLOAT_EQ(glossyEdgeWeight(0.f, 5.f, 0.2f, 1.f), 1.f);
}

TEST(GlossySampling, BatchedDiscOffsetsAreTheOnesOfEachSample) {
  testing::MockScene scene;
  ShadingContext ctx(scene, SampleKey::forPixel(3, 4), 2);
  for (GlossyPattern pattern : {GlossyPattern::Qmc, GlossyPattern::Independent}) {
    for (int count : {1, 5, 16}) {
      Vec2 batch[16];
      glossyDiscOffsets(ctx, 77, pattern, 3, count, 32, batch);
      for (int k = 0; k < count; ++k) {
        const Vec2 one =
            glossyDiscOffset(glossySample(ctx, 77, pattern, 3 + static_cast<uint32_t>(k), 32));
        EXPECT_EQ(batch[k], one) << k;
        EXPECT_LE(batch[k].length(), 1.f + 1e-6f);
      }
    }
  }
}

// Records the context each trace() leaves from.
class TraceStateRecorder : public testing::MockScene {
 public:
  struct State {
    bool termSink, insideGlossySamples;
    const Shader* materialEnvironment;
    uint64_t sampleId;
  };
  mutable std::vector<State> states;
  TraceResult trace(const ShadingContext& from, const Vec3&, RayKind, float,
                    uint64_t sampleId) const override {
    states.push_back(
        {from.termSink() != nullptr, from.insideGlossySamples, from.materialEnvironment, sampleId});
    return {};
  }
};

TEST(GlossySampling, RaysLeaveWithoutTermsAndTheContextIsRestored) {
  TraceStateRecorder scene;
  TermSink terms(0);
  testing::ConstantShader materialEnv(Color(1.f, 0.f, 0.f)), missEnv(Color(0.f, 1.f, 0.f));
  ShadingContext ctx(scene, SampleKey::forPixel(1, 1), 0);
  ctx.setTermSink(&terms);
  ctx.materialEnvironment = &materialEnv;
  const Vec3 dirs[3] = {Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3(1, 0, 0)};
  const uint64_t ids[3] = {11, 12, 13};
  TraceResult out[3];

  traceGlossyRays(ctx, GlossyRays{RayKind::Reflection, 0.f, true, &missEnv}, dirs, 3, ids, out);
  ASSERT_EQ(scene.states.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_FALSE(scene.states[i].termSink);
    EXPECT_TRUE(scene.states[i].insideGlossySamples);
    EXPECT_EQ(scene.states[i].materialEnvironment, &missEnv);
    EXPECT_EQ(scene.states[i].sampleId, ids[i]);
  }
  EXPECT_EQ(ctx.termSink(), &terms);
  EXPECT_FALSE(ctx.insideGlossySamples);
  EXPECT_EQ(ctx.materialEnvironment, &materialEnv);

  // No miss environment of its own: the material's stays; one sample: not nested.
  scene.states.clear();
  traceGlossyRays(ctx, GlossyRays{RayKind::Refraction, 0.f, false, nullptr}, dirs, 1, ids, out);
  ASSERT_EQ(scene.states.size(), 1u);
  EXPECT_FALSE(scene.states[0].insideGlossySamples);
  EXPECT_EQ(scene.states[0].materialEnvironment, &materialEnv);
  EXPECT_EQ(ctx.termSink(), &terms);
}

}  // namespace
}  // namespace pf
