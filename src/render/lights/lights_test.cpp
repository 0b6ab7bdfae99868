// Each light type at known geometry with a mock scene: falloff, cone and
// penumbra, shadows and their offset, area sampling and soft-shadow
// convergence, determinism, user lights and load errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/lights/light_factory.h"
#include "shaders/registry.h"
#include "shaders/testing/mock_scene.h"

namespace pf {
namespace {

using testing::MockScene;

constexpr float kDeg = kPi / 180.f;

struct Fixture {
  MockScene scene;
  ShadingContext ctx{scene, SampleKey::forPixel(11, 5), 0};
  Fixture() { ctx.hit = testing::facingHit(); }  // at the origin, N = +Z
};

// Values as the scene parser would write them (type-checked against the table).
void setValue(LightDesc& d, const std::string& key, ParamValue v) {
  d.params[key].value = std::move(v);
}
void setVector(LightDesc& d, const std::string& key, Vec3 v) {
  setValue(d, key, ParamValue::ofVector(v.x, v.y, v.z));
}
void setScalar(LightDesc& d, const std::string& key, float v) {
  setValue(d, key, ParamValue::ofScalar(v));
}
void setInteger(LightDesc& d, const std::string& key, int v) {
  setValue(d, key, ParamValue::ofInteger(v));
}
void setBoolean(LightDesc& d, const std::string& key, bool v) {
  setValue(d, key, ParamValue::ofBoolean(v));
}
void setColor(LightDesc& d, const std::string& key, Color c) {
  setValue(d, key, ParamValue::ofColor(c.r, c.g, c.b, c.a));
}
void setString(LightDesc& d, const std::string& key, const std::string& v) {
  ParamValue p = ParamValue::ofType(ParamType::String);
  p.string = v;
  setValue(d, key, p);
}
void setShader(LightDesc& d, const std::string& key, const std::string& node) {
  ParamValue p = ParamValue::ofType(ParamType::Shader);
  p.shader = node;
  setValue(d, key, p);
}

LightDesc describe(const std::string& type) {
  LightDesc d;
  d.name = type + "_light";
  d.type = type;
  return d;
}

std::unique_ptr<Light> make(const LightDesc& d, LightBuildContext ctx = {}) {
  return createLight(d, ctx);
}

void expectError(const LightDesc& d, const std::string& needle) {
  try {
    make(d);
    ADD_FAILURE() << d.type << " accepted; expected an error mentioning " << needle;
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find(d.name), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

// --- point --------------------------------------------------------------------

TEST(PointLight, ColorTimesIntensityWithoutFalloffByDefault) {
  Fixture f;
  LightDesc d = describe("point");
  setColor(d, "color", Color(1.f, 0.5f, 0.25f));
  setScalar(d, "intensity", 4.f);
  setVector(d, "position", Vec3(3.f, 0.f, 4.f));
  auto light = make(d);
  LightSample s;
  ASSERT_TRUE(light->sample(f.ctx, 0, s));
  EXPECT_EQ(light->sampleCount(), 1);
  EXPECT_FLOAT_EQ(s.color.r, 4.f);
  EXPECT_FLOAT_EQ(s.color.g, 2.f);
  EXPECT_FLOAT_EQ(s.color.b, 1.f);
  EXPECT_FLOAT_EQ(s.distance, 5.f);
  EXPECT_NEAR(s.direction.x, 0.6f, 1e-6f);
  EXPECT_NEAR(s.direction.z, 0.8f, 1e-6f);
  EXPECT_NEAR(s.dotNL, 0.8f, 1e-6f);
  EXPECT_EQ(light->name(), "point_light");
}

TEST(PointLight, FalloffModes) {
  auto at = [](const std::string& falloff, float distance, float start = 0.f, float stop = 0.f) {
    Fixture f;
    LightDesc d = describe("point");
    setString(d, "falloff", falloff);
    setScalar(d, "falloff_start", start);
    setScalar(d, "falloff_stop", stop);
    setVector(d, "position", Vec3(0.f, 0.f, distance));
    LightSample s;
    return make(d)->sample(f.ctx, 0, s) ? s.color.r : 0.f;
  };
  EXPECT_FLOAT_EQ(at("none", 10.f), 1.f);
  EXPECT_FLOAT_EQ(at("inverse_square", 2.f), 0.25f);
  EXPECT_FLOAT_EQ(at("inverse_square", 10.f), 0.01f);
  EXPECT_FLOAT_EQ(at("linear", 1.f, 2.f, 6.f), 1.f);
  EXPECT_FLOAT_EQ(at("linear", 3.f, 2.f, 6.f), 0.75f);
  EXPECT_FLOAT_EQ(at("linear", 5.f, 2.f, 6.f), 0.25f);
  EXPECT_FLOAT_EQ(at("linear", 7.f, 2.f, 6.f), 0.f);
}

TEST(PointLight, FalloffErrorsNameTheLight) {
  LightDesc d = describe("point");
  setString(d, "falloff", "cubic");
  expectError(d, "cubic");
  setString(d, "falloff", "linear");
  setScalar(d, "falloff_start", 3.f);
  setScalar(d, "falloff_stop", 3.f);
  expectError(d, "falloff");
}

// --- shadows ------------------------------------------------------------------

TEST(Shadows, OccludedSamplesAreDroppedAndRaysStartOffTheSurface) {
  Fixture f;
  f.scene.occluder = [](const Vec3&, const Vec3&, float) { return true; };
  LightDesc d = describe("point");
  setVector(d, "position", Vec3(0.f, 0.f, 2.f));
  LightSample s;
  EXPECT_FALSE(make(d)->sample(f.ctx, 0, s));
  EXPECT_EQ(f.scene.occlusionQueries, 1);
  // The ray leaves above the surface, toward the light, and stops short of it.
  EXPECT_GT(f.scene.lastShadowOrigin.z, 0.f);
  EXPECT_LT(f.scene.lastShadowOrigin.z, 1e-3f);
  EXPECT_FLOAT_EQ(f.scene.lastShadowDir.z, 1.f);
  EXPECT_LT(f.scene.lastShadowDistance, 2.f);
  EXPECT_GT(f.scene.lastShadowDistance, 1.999f);

  setBoolean(d, "shadows", false);  // per light
  EXPECT_TRUE(make(d)->sample(f.ctx, 0, s));
  EXPECT_EQ(f.scene.occlusionQueries, 1);
  setBoolean(d, "shadows", true);
  f.scene.shadows = false;  // globally (options.shadows)
  EXPECT_TRUE(make(d)->sample(f.ctx, 0, s));
  EXPECT_EQ(f.scene.occlusionQueries, 1);
}

TEST(Shadows, NoShadowRayForLightsBelowTheSurface) {
  Fixture f;
  LightDesc d = describe("point");
  setVector(d, "position", Vec3(0.f, 0.f, -2.f));
  LightSample s;
  EXPECT_FALSE(make(d)->sample(f.ctx, 0, s));
  EXPECT_EQ(f.scene.occlusionQueries, 0);
}

// --- spot ---------------------------------------------------------------------

TEST(SpotLight, ConeEdgeAndPenumbra) {
  // A spot 1 above the origin pointing down; the shaded point moves along X.
  auto at = [](float angleDeg, float penumbraDeg) {
    Fixture f;
    f.ctx.hit.P = Vec3(std::tan(angleDeg * kDeg), 0.f, 0.f);
    LightDesc d = describe("spot");
    setVector(d, "position", Vec3(0.f, 0.f, 1.f));
    setVector(d, "direction", Vec3(0.f, 0.f, -1.f));
    setScalar(d, "cone", 60.f);  // half-angle 30
    setScalar(d, "penumbra", penumbraDeg);
    LightSample s;
    return make(d)->sample(f.ctx, 0, s) ? s.color.r : 0.f;
  };
  // Hard edge.
  EXPECT_FLOAT_EQ(at(0.f, 0.f), 1.f);
  EXPECT_FLOAT_EQ(at(29.5f, 0.f), 1.f);
  EXPECT_FLOAT_EQ(at(30.5f, 0.f), 0.f);
  // 10 degrees of penumbra inside the cone: full up to 20, smoothstep to 0 at 30.
  EXPECT_FLOAT_EQ(at(19.5f, 10.f), 1.f);
  EXPECT_NEAR(at(25.f, 10.f), 0.5f, 1e-4f);
  float t = 0.25f;  // at 27.5 degrees
  EXPECT_NEAR(at(27.5f, 10.f), t * t * (3.f - 2.f * t), 1e-4f);
  EXPECT_GT(at(22.f, 10.f), at(24.f, 10.f));
  EXPECT_FLOAT_EQ(at(30.5f, 10.f), 0.f);
}

TEST(SpotLight, InvalidConesAreErrors) {
  LightDesc d = describe("spot");
  setScalar(d, "cone", 0.f);
  expectError(d, "cone");
  setScalar(d, "cone", 40.f);
  setScalar(d, "penumbra", 25.f);
  expectError(d, "penumbra");
}

// --- directional --------------------------------------------------------------

TEST(DirectionalLight, ParallelLightFromInfinitelyFar) {
  Fixture f;
  LightDesc d = describe("directional");
  setVector(d, "direction", Vec3(0.f, -1.f, -1.f));  // travelling down and toward -Y
  setScalar(d, "intensity", 2.f);
  auto light = make(d);
  LightSample s;
  for (Vec3 p : {Vec3(0.f), Vec3(100.f, -50.f, 3.f)}) {
    f.ctx.hit.P = p;
    ASSERT_TRUE(light->sample(f.ctx, 0, s));
    EXPECT_FLOAT_EQ(s.color.r, 2.f);
    EXPECT_NEAR(s.direction.y, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(s.direction.z, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(s.dotNL, std::sqrt(0.5f), 1e-6f);
    EXPECT_TRUE(std::isinf(s.distance));
  }
  EXPECT_TRUE(std::isinf(f.scene.lastShadowDistance));
}

// --- area lights ----------------------------------------------------------------

TEST(RectLight, SamplesCoverTheRectangleAndAreCosineWeighted) {
  Fixture f;
  LightDesc d = describe("rect");
  setVector(d, "position", Vec3(0.f, 0.f, 4.f));
  setVector(d, "u_axis", Vec3(2.f, 0.f, 0.f));
  setVector(d, "v_axis", Vec3(0.f, 1.f, 0.f));
  setVector(d, "direction", Vec3(0.f, 0.f, -1.f));  // facing the shaded point
  setInteger(d, "samples", 64);
  auto light = make(d);
  ASSERT_EQ(light->sampleCount(), 64);
  float minX = 9.f, maxX = -9.f, minY = 9.f, maxY = -9.f;
  int left = 0;
  for (int i = 0; i < 64; ++i) {
    LightSample s;
    ASSERT_TRUE(light->sample(f.ctx, i, s));
    Vec3 p = s.direction * s.distance;
    EXPECT_NEAR(p.z, 4.f, 1e-4f);
    minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
    minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
    left += p.x < 0.f;
    // The emitter cosine equals the receiver cosine here (parallel planes).
    EXPECT_NEAR(s.color.r, s.dotNL, 1e-5f);
  }
  EXPECT_GE(minX, -1.f);
  EXPECT_LE(maxX, 1.f);
  EXPECT_LT(minX, -0.9f);
  EXPECT_GT(maxX, 0.9f);
  EXPECT_GE(minY, -0.5f);
  EXPECT_LE(maxY, 0.5f);
  EXPECT_EQ(left, 32);  // stratified
}

TEST(RectLight, OneSided) {
  Fixture f;
  LightDesc d = describe("rect");
  setVector(d, "position", Vec3(0.f, 0.f, 4.f));
  setVector(d, "u_axis", Vec3(1.f, 0.f, 0.f));
  setVector(d, "v_axis", Vec3(0.f, 1.f, 0.f));
  setVector(d, "direction", Vec3(0.f, 0.f, 1.f));  // facing away
  setInteger(d, "samples", 16);
  auto light = make(d);
  for (int i = 0; i < 16; ++i) {
    LightSample s;
    EXPECT_FALSE(light->sample(f.ctx, i, s));
  }
}

TEST(DiscLight, SamplesLieOnTheDisc) {
  Fixture f;
  LightDesc d = describe("disc");
  setVector(d, "position", Vec3(1.f, 0.f, 3.f));
  setVector(d, "direction", Vec3(0.f, 0.f, -1.f));
  setScalar(d, "radius", 0.5f);
  setInteger(d, "samples", 32);
  auto light = make(d);
  float maxR = 0.f;
  for (int i = 0; i < 32; ++i) {
    LightSample s;
    ASSERT_TRUE(light->sample(f.ctx, i, s));
    Vec3 p = s.direction * s.distance;
    EXPECT_NEAR(p.z, 3.f, 1e-4f);
    float r = std::hypot(p.x - 1.f, p.y);
    EXPECT_LE(r, 0.5f + 1e-5f);
    maxR = std::max(maxR, r);
  }
  EXPECT_GT(maxR, 0.4f);
}

TEST(SphereLight, SamplesLieOnTheVisibleCap) {
  Fixture f;
  LightDesc d = describe("sphere");
  setVector(d, "position", Vec3(0.f, 1.f, 3.f));
  setScalar(d, "radius", 0.75f);
  setInteger(d, "samples", 64);
  auto light = make(d);
  const Vec3 c = d.params.at("position").value.vector;
  for (int i = 0; i < 64; ++i) {
    LightSample s;
    ASSERT_TRUE(light->sample(f.ctx, i, s));
    Vec3 p = s.direction * s.distance;
    EXPECT_NEAR(length(p - c), 0.75f, 1e-4f);
    EXPECT_GE(dot(p - c, f.ctx.hit.P - c), -1e-4f);  // faces the shaded point
    EXPECT_FLOAT_EQ(s.color.r, 1.f);                 // no cosine weight
  }
}

TEST(AreaLights, InvalidShapesAreErrors) {
  LightDesc rect = describe("rect");
  setVector(rect, "u_axis", Vec3(1.f, 0.f, 0.f));
  setVector(rect, "v_axis", Vec3(2.f, 0.f, 0.f));
  expectError(rect, "area");
  LightDesc disc = describe("disc");
  setScalar(disc, "radius", 0.f);
  expectError(disc, "radius");
  LightDesc sphere = describe("sphere");
  setInteger(sphere, "samples", 0);
  expectError(sphere, "samples");
}

// Soft shadow of a half-plane occluder (z = 1, x < 0) under a rect light
// (z = 2, x in [-0.5, 0.5]) seen from the ground z = 0: the penumbra spans
// x in [-0.5, 0.5]. The lit fraction of the shader-side average converges to
// a dense numerical reference as samples grow.
float litFraction(int samples, float x, bool occluded) {
  Fixture f;
  if (occluded)
    f.scene.occluder = [](const Vec3& o, const Vec3& dir, float maxDistance) {
      float t = (1.f - o.z) / dir.z;
      return t > 0.f && t < maxDistance && o.x + t * dir.x < 0.f;
    };
  f.ctx.hit.P = Vec3(x, 0.f, 0.f);
  LightDesc d = describe("rect");
  setVector(d, "position", Vec3(0.f, 0.f, 2.f));
  setVector(d, "u_axis", Vec3(1.f, 0.f, 0.f));
  setVector(d, "v_axis", Vec3(0.f, 1.f, 0.f));
  setVector(d, "direction", Vec3(0.f, 0.f, -1.f));
  setInteger(d, "samples", samples);
  auto light = make(d);
  float sum = 0.f;
  for (int i = 0; i < samples; ++i) {
    LightSample s;
    if (light->sample(f.ctx, i, s)) sum += s.color.r * s.dotNL;
  }
  return sum;
}

float referenceFraction(float x) {
  const int n = 1000;  // midpoint rule over the light
  double lit = 0.0, all = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double lx = -0.5 + (i + 0.5) / n, ly = -0.5 + (j + 0.5) / n;
      double dx = lx - x, dy = ly, dz = 2.0, len = std::sqrt(dx * dx + dy * dy + dz * dz);
      double w = (dz / len) * (dz / len);  // emitter cosine * receiver cosine
      all += w;
      if (0.5 * (x + lx) >= 0.0) lit += w;  // crosses z = 1 at x >= 0
    }
  }
  return static_cast<float>(lit / all);
}

TEST(AreaLights, SoftShadowConvergesWithSamples) {
  const std::vector<float> xs = {-0.4f, -0.25f, -0.1f, 0.f, 0.1f, 0.25f, 0.4f};
  std::vector<float> reference;
  for (float x : xs) reference.push_back(referenceFraction(x));
  auto meanError = [&](int samples) {
    double e = 0.0;
    for (size_t i = 0; i < xs.size(); ++i)
      e += std::abs(litFraction(samples, xs[i], true) / litFraction(samples, xs[i], false) -
                    reference[i]);
    return e / xs.size();
  };
  double e4 = meanError(4), e16 = meanError(16), e256 = meanError(256);
  EXPECT_LT(e256, 0.01);
  EXPECT_LT(e256, e16);
  EXPECT_LT(e16, e4);
  // Outside the penumbra: fully dark and fully lit at any sample count.
  for (int n : {1, 16, 256}) {
    EXPECT_EQ(litFraction(n, -0.55f, true), 0.f);
    EXPECT_EQ(litFraction(n, 0.55f, true), litFraction(n, 0.55f, false));
  }
  // The measured penumbra (partly lit points) widens toward [-0.5, 0.5].
  auto penumbraWidth = [](int samples) {
    float lo = 1e9f, hi = -1e9f;
    for (int i = 0; i <= 120; ++i) {
      float x = -0.6f + i * 0.01f;
      float lit = litFraction(samples, x, true), all = litFraction(samples, x, false);
      if (lit > 0.f && lit < all) lo = std::min(lo, x), hi = std::max(hi, x);
    }
    return hi > lo ? hi - lo : 0.f;
  };
  EXPECT_EQ(penumbraWidth(1), 0.f);  // one sample: a hard shadow
  EXPECT_NEAR(penumbraWidth(256), 1.f, 0.05f);
}

// --- determinism ----------------------------------------------------------------

TEST(AreaLights, SamplesAreDeterministicPerLightName) {
  LightDesc d = describe("disc");
  setVector(d, "position", Vec3(0.f, 0.f, 3.f));
  setVector(d, "direction", Vec3(0.f, 0.f, -1.f));
  setInteger(d, "samples", 8);
  auto a = make(d), b = make(d);
  d.name = "another";
  auto c = make(d);
  Fixture f1, f2;
  int differs = 0;
  for (int i = 0; i < 8; ++i) {
    LightSample sa, sb, sc;
    ASSERT_TRUE(a->sample(f1.ctx, i, sa));
    ASSERT_TRUE(b->sample(f2.ctx, i, sb));
    ASSERT_TRUE(c->sample(f1.ctx, i, sc));
    EXPECT_EQ(sa.direction, sb.direction);  // bit-identical
    EXPECT_EQ(sa.color.r, sb.color.r);
    differs += sa.direction != sc.direction;
  }
  EXPECT_GT(differs, 4);
}

// --- user lights ------------------------------------------------------------------

TEST(UserLight, ShaderColorAlongTheNormalWithoutWritingTerms) {
  Fixture f;
  TermSink sink;
  f.ctx.setTermSink(&sink);
  testing::ConstantShader occlusion(Color(0.25f, 0.5f, 0.75f, 1.f), /*writesOcclusion=*/true);
  LightDesc d = describe("user");
  setShader(d, "shader", "occ");
  setColor(d, "color", Color(2.f, 2.f, 2.f));
  LightBuildContext ctx;
  ctx.findShader = [&](const std::string& name) -> const Shader* {
    return name == "occ" ? &occlusion : nullptr;
  };
  ctx.group = 1;
  auto light = make(d, ctx);
  EXPECT_EQ(light->group(), 1);
  LightSample s;
  ASSERT_TRUE(light->sample(f.ctx, 0, s));
  EXPECT_FLOAT_EQ(s.color.r, 0.5f);
  EXPECT_FLOAT_EQ(s.color.b, 1.5f);
  EXPECT_EQ(s.dotNL, 1.f);
  EXPECT_EQ(s.direction, f.ctx.hit.N);
  // Lighting terms stay the illumination shader's; the light shader's utility
  // passes (an occlusion shader's occlusion) reach the camera hit's.
  EXPECT_EQ(sink.get(Term::Occlusion).r, 9.f);
  EXPECT_TRUE(sink.get(Term::Ambient).isBlack());
  EXPECT_EQ(f.scene.occlusionQueries, 0);

  setShader(d, "shader", "missing");
  try {
    make(d, ctx);
    ADD_FAILURE() << "unknown shader accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
  }
}

TEST(UserLight, AddsNothingWhileAUserLightIsBeingEvaluated) {
  // A user light's shader that samples lights would reach the user light again:
  // there it adds nothing, so the recursion ends at one level.
  Fixture f;
  testing::ConstantShader white(Color(1.f, 1.f, 1.f, 1.f));
  LightDesc d = describe("user");
  setShader(d, "shader", "white");
  LightBuildContext ctx;
  ctx.findShader = [&](const std::string&) -> const Shader* { return &white; };
  auto light = make(d, ctx);
  LightSample s;
  EXPECT_TRUE(light->sample(f.ctx, 0, s));
  f.ctx.insideUserLight = true;
  EXPECT_FALSE(light->sample(f.ctx, 0, s));
}

TEST(LightTables, EveryTypeBuildsFromItsDefaultsAndRefusesOtherTypesKeys) {
  testing::ConstantShader white(Color(1.f, 1.f, 1.f, 1.f));
  LightBuildContext ctx;
  ctx.findShader = [&](const std::string&) -> const Shader* { return &white; };
  for (const LightType* type : builtinLights().types()) {
    LightDesc d = describe(type->name);
    if (type->name == "user") setShader(d, "shader", "white");  // its one required key
    EXPECT_NO_THROW(make(d, ctx)) << type->name;
    for (const ParamDecl& row : type->params)
      EXPECT_EQ(type->findParam(row.name), &row) << type->name << "." << row.name;
    for (const ParamDecl& common : lightCommonParams())
      EXPECT_EQ(std::count_if(type->params.begin(), type->params.end(),
                              [&](const ParamDecl& p) { return p.name == common.name; }),
                0)
          << type->name << " redeclares the common key " << common.name;
  }
  LightDesc directional = describe("directional");
  setString(directional, "falloff", "inverse_square");
  expectError(directional, "\"falloff\" does not apply to a directional light");
}

TEST(LightFactory, UnknownTypeIsAnError) {
  LightDesc d = describe("laser");
  expectError(d, "laser");
}

// --- through an illumination shader ---------------------------------------------

TEST(LightsWithShaders, LambertUnderAPointLightWithInverseSquareFalloff) {
  Fixture f;
  TermSink sink;
  f.ctx.setTermSink(&sink);
  LightDesc d = describe("point");
  setVector(d, "position", Vec3(0.f, 3.f, 4.f));
  setString(d, "falloff", "inverse_square");
  setScalar(d, "intensity", 50.f);
  f.scene.addLight(make(d));
  const ShaderType& type = builtinShader("mib_illum_lambert");
  ShaderBuildContext build;
  build.lightCount = 1;
  auto shader = type.create(testing::makeInputs(type, {{"diffuse", testing::color(1.f, 1.f, 1.f)},
                                                       {"mode", testing::integer(4)}}),
                            build);
  Color c = shader->eval(f.ctx);
  EXPECT_NEAR(c.r, 50.f / 25.f * 0.8f, 1e-5f);  // intensity / d^2 * cos
}

}  // namespace
}  // namespace pf
