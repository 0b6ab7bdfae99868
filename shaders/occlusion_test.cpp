// mib_amb_occlusion, mib_fg_occlusion and mib_bent_normal_env against a
// scripted scene (no renderer): probe directions, label rules, falloff,
// output modes, encodings, coordinate spaces and the utility terms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "passes/terms.h"
#include "shaders/registry.h"
#include "shaders/testing/mock_scene.h"

namespace pf {
namespace {

using testing::Arg;
using testing::makeInputs;

struct ProbeCall {
  Vec3 origin, dir;
  float tnear, tfar;
  RayKind kind;
};

// Every ray meets the same scripted hits (distance, label), nearest first;
// probe()/anyHit() honour tnear/tfar like Embree and record each call.
class ScriptedScene : public testing::MockScene {
 public:
  std::vector<std::pair<float, int>> hits;
  Color env{0.f, 0.f, 0.f, 0.f};
  Mat4 cameraMatrix;
  bool fgEnabled = false;
  FinalGatherResult fg;
  mutable int gathers = 0;
  mutable std::vector<ProbeCall> calls;
  mutable std::vector<const Shader*> envShaders;
  mutable std::vector<Vec3> envDirs;

  bool probe(const Vec3& o, const Vec3& d, float tnear, float tfar, float /*time*/, RayKind kind,
             ProbeHit& out) const override {
    calls.push_back({o, d, tnear, tfar, kind});
    for (const auto& [t, label] : hits)
      if (t > tnear && (tfar <= 0.f || t < tfar)) {
        out.distance = t;
        out.label = label;
        out.instance = 1;
        return true;
      }
    return false;
  }
  bool anyHit(const Vec3& o, const Vec3& d, float tnear, float tfar, float time,
              RayKind kind) const override {
    ProbeHit h;
    return probe(o, d, tnear, tfar, time, kind, h);
  }
  Color environment(const ShadingContext&, const Vec3& dir, const Shader* shader) const override {
    envShaders.push_back(shader);
    envDirs.push_back(dir);
    return env;
  }
  const Mat4& worldToCamera() const override { return cameraMatrix; }
  bool finalGatherEnabled() const override { return fgEnabled; }
  FinalGatherResult finalGather(const ShadingContext&) const override {
    ++gathers;
    return fg;
  }
};

struct Fixture {
  ScriptedScene scene;
  TermSink sink;
  ShadingContext ctx{scene, SampleKey::forPixel(5, 9), 0};
  std::unique_ptr<Shader> shader;

  Fixture() {
    ctx.hit = testing::facingHit();
    ctx.hit.label = 2;
    ctx.setTermSink(&sink);
  }
  void build(const ShaderType& type, const std::map<std::string, Arg>& args) {
    shader = type.create(makeInputs(type, args), ShaderBuildContext{});
    shader->setIdentity("occ", 0x1234);
  }
  Color eval() {
    sink.clear();
    scene.calls.clear();
    return shader->eval(ctx);
  }
};

Arg flag(bool b) {
  return testing::literal(ParamValue::ofBoolean(b));
}
Arg rgba(float r, float g, float b, float a) {
  return testing::literal(ParamValue::ofColor(r, g, b, a));
}

void expectColor(const Color& c, const Color& want, float tol) {
  EXPECT_NEAR(c.r, want.r, tol);
  EXPECT_NEAR(c.g, want.g, tol);
  EXPECT_NEAR(c.b, want.b, tol);
  EXPECT_NEAR(c.a, want.a, tol);
}

Vec3 decode(const Color& c) {
  return Vec3(c.r * 2.f - 1.f, c.g * 2.f - 1.f, c.b * 2.f - 1.f);
}

float angleBetween(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(dot(normalize(a), normalize(b)), -1.f, 1.f));
}

// --- tables -------------------------------------------------------------------

TEST(OcclusionTables, DeclaredAsTheReferenceWithItsDefaults) {
  const ShaderType& t = builtinShader("mib_amb_occlusion");
  std::vector<std::string> names;
  for (const ParamDecl& d : t.params) names.push_back(d.name);
  EXPECT_EQ(names, (std::vector<std::string>{"samples", "bright", "dark", "spread", "max_distance",
                                             "reflective", "output_mode", "occlusion_in_alpha",
                                             "falloff", "id_inclexcl", "id_nonself"}));
  EXPECT_EQ(t.findParam("samples")->defaultValue.integer, 16);
  EXPECT_EQ(t.findParam("bright")->defaultValue.color.a, 1.f);
  EXPECT_TRUE(t.findParam("dark")->defaultValue.color.isBlack());
  EXPECT_EQ(t.findParam("dark")->defaultValue.color.a, 0.f);
  EXPECT_FLOAT_EQ(t.findParam("spread")->defaultValue.scalar, 0.8f);
  EXPECT_FLOAT_EQ(t.findParam("falloff")->defaultValue.scalar, 1.f);
  EXPECT_FALSE(t.findParam("reflective")->defaultValue.boolean);

  const ShaderType& b = builtinShader("mib_bent_normal_env");
  names.clear();
  for (const ParamDecl& d : b.params) names.push_back(d.name);
  EXPECT_EQ(names, (std::vector<std::string>{"bent_normals", "occlusion_in_alpha", "occlusion",
                                             "strength", "environment", "coordinate_space",
                                             "env_samples", "samples_spread", "matrix"}));
  EXPECT_TRUE(b.findParam("occlusion_in_alpha")->defaultValue.boolean);
  EXPECT_FLOAT_EQ(b.findParam("strength")->defaultValue.scalar, 0.2f);
  EXPECT_EQ(b.findParam("coordinate_space")->defaultValue.integer, 2);
  EXPECT_EQ(b.findParam("env_samples")->defaultValue.integer, 1);
  EXPECT_EQ(b.findParam("environment")->type, ParamType::Shader);
  EXPECT_EQ(b.findParam("matrix")->type, ParamType::Transform);

  const ShaderType& f = builtinShader("mib_fg_occlusion");
  ASSERT_EQ(f.params.size(), 1u);
  EXPECT_EQ(f.params[0].name, "result_when_fg_is_off");
  EXPECT_EQ(f.params[0].defaultValue.color.r, 1.f);
  for (const ShaderType* type : {&t, &b, &f}) {
    EXPECT_NE(builtinShaders().find(type->name), nullptr) << type->name;
    for (const ParamDecl& d : type->params) EXPECT_FALSE(d.doc.empty()) << d.name;
  }
}

TEST(MibAmbOcclusion, InvalidModesAndSampleCountsAreInputErrors) {
  Fixture f;
  EXPECT_THROW(f.build(builtinShader("mib_amb_occlusion"), {{"output_mode", testing::integer(5)}}),
               InputError);
  EXPECT_THROW(f.build(builtinShader("mib_amb_occlusion"), {{"samples", testing::integer(0)}}),
               InputError);
  EXPECT_THROW(
      f.build(builtinShader("mib_bent_normal_env"), {{"coordinate_space", testing::integer(7)}}),
      InputError);
}

// --- probe directions ------------------------------------------------------------

TEST(MibAmbOcclusion, SpreadZeroProbesTheNormalOnly) {
  Fixture f;
  f.build(builtinShader("mib_amb_occlusion"),
          {{"spread", testing::scalar(0.f)}, {"samples", testing::integer(8)}});
  f.eval();
  ASSERT_EQ(f.scene.calls.size(), 8u);
  for (const ProbeCall& c : f.scene.calls) {
    EXPECT_NEAR(angleBetween(c.dir, f.ctx.hit.N), 0.f, 1e-3f);
    EXPECT_EQ(c.kind, RayKind::Occlusion);
    EXPECT_EQ(c.tfar, 0.f);  // unbounded
  }
}

TEST(MibAmbOcclusion, SpreadOneCoversTheHemisphereCosineWeighted) {
  Fixture f;
  const int n = 256;
  f.build(builtinShader("mib_amb_occlusion"),
          {{"spread", testing::scalar(1.f)}, {"samples", testing::integer(n)}});
  f.eval();
  ASSERT_EQ(f.scene.calls.size(), static_cast<size_t>(n));
  double meanCos = 0.0;
  for (const ProbeCall& c : f.scene.calls) {
    EXPECT_GE(dot(c.dir, f.ctx.hit.N), 0.f);
    meanCos += dot(c.dir, f.ctx.hit.N);
  }
  // E[cos] of a cosine-weighted hemisphere is 2/3; stratified, 256 points land within 0.01.
  EXPECT_NEAR(meanCos / n, 2.0 / 3.0, 0.01);
}

TEST(MibAmbOcclusion, ReflectiveProbesAroundTheMirrorDirection) {
  Fixture f;
  f.ctx.hit.I = normalize(Vec3(1.f, 0.f, -1.f));  // 45 degrees
  f.ctx.hit.dotNd = dot(f.ctx.hit.I, f.ctx.hit.N);
  const Vec3 R = reflect(f.ctx.hit.I, f.ctx.hit.N);
  f.build(builtinShader("mib_amb_occlusion"), {{"reflective", flag(true)},
                                               {"spread", testing::scalar(0.f)},
                                               {"samples", testing::integer(4)}});
  f.eval();
  ASSERT_EQ(f.scene.calls.size(), 4u);
  for (const ProbeCall& c : f.scene.calls) EXPECT_NEAR(angleBetween(c.dir, R), 0.f, 1e-3f);

  // With a spread the reflecting normals tilt by at most atan(s / (1 - s)),
  // so the probes stay within twice that of R (minus those below the surface).
  const float s = 0.2f;
  f.build(builtinShader("mib_amb_occlusion"), {{"reflective", flag(true)},
                                               {"spread", testing::scalar(s)},
                                               {"samples", testing::integer(64)}});
  f.eval();
  float widest = 0.f;
  for (const ProbeCall& c : f.scene.calls) widest = std::max(widest, angleBetween(c.dir, R));
  EXPECT_LE(widest, 2.f * std::atan(s / (1.f - s)) + 1e-4f);
  EXPECT_GT(widest, 0.1f);
}

TEST(MibAmbOcclusion, ProbesBelowTheGeometricSurfaceAreNotCounted) {
  Fixture f;
  // A bumped shading normal tilted 60 degrees from Ng: part of its hemisphere is below.
  f.ctx.hit.N = normalize(Vec3(std::sin(1.0472f), 0.f, std::cos(1.0472f)));
  f.build(builtinShader("mib_amb_occlusion"),
          {{"spread", testing::scalar(1.f)}, {"samples", testing::integer(64)}});
  Color c = f.eval();
  EXPECT_LT(f.scene.calls.size(), 64u);
  EXPECT_GT(f.scene.calls.size(), 32u);
  for (const ProbeCall& call : f.scene.calls) EXPECT_GE(dot(call.dir, f.ctx.hit.Ng), 0.f);
  expectColor(c, Color(1.f, 1.f, 1.f, 1.f), 0.f);  // nothing there: fully open
}

// --- distances and labels ------------------------------------------------------------

TEST(MibAmbOcclusion, MaxDistanceBoundsTheProbesAndFalloffShapesTheirWeight) {
  Fixture f;
  f.scene.hits = {{0.5f, 0}};
  f.build(builtinShader("mib_amb_occlusion"), {{"max_distance", testing::scalar(2.f)},
                                               {"falloff", testing::scalar(2.f)},
                                               {"samples", testing::integer(8)}});
  Color c = f.eval();
  for (const ProbeCall& call : f.scene.calls) EXPECT_EQ(call.tfar, 2.f);
  // Every probe hits at 0.5 of 2: f = 0.25^2, so occ = 0.0625 exactly.
  expectColor(c, Color(0.0625f, 0.0625f, 0.0625f, 0.0625f), 1e-6f);

  f.build(builtinShader("mib_amb_occlusion"), {{"max_distance", testing::scalar(2.f)},
                                               {"falloff", testing::scalar(0.f)}});  // <= 0 means 1
  EXPECT_NEAR(f.eval().r, 0.25f, 1e-6f);

  f.build(builtinShader("mib_amb_occlusion"),
          {{"max_distance", testing::scalar(0.4f)}});  // beyond reach
  EXPECT_EQ(f.eval().r, 1.f);

  f.build(builtinShader("mib_amb_occlusion"), {});  // unbounded: any hit occludes fully
  EXPECT_EQ(f.eval().r, 0.f);
}

TEST(MibAmbOcclusion, LabelRulesRejectHitsAndTheProbeContinuesPastThem) {
  Fixture f;
  f.scene.hits = {{0.3f, 2}, {0.6f, 3}};
  auto occlusionWith = [&](std::map<std::string, Arg> args) {
    args["max_distance"] = testing::scalar(1.f);  // occ = hit distance, to see which hit counted
    args["samples"] = testing::integer(4);
    f.build(builtinShader("mib_amb_occlusion"), args);
    return f.eval().r;
  };
  EXPECT_NEAR(occlusionWith({}), 0.3f, 1e-6f);
  EXPECT_NEAR(occlusionWith({{"id_inclexcl", testing::integer(3)}}), 0.6f, 1e-6f);
  EXPECT_GT(f.scene.calls[1].tnear, 0.3f);  // the second probe starts past the rejected hit
  EXPECT_LT(f.scene.calls[1].tnear, 0.3001f);
  EXPECT_NEAR(occlusionWith({{"id_inclexcl", testing::integer(2)}}), 0.3f, 1e-6f);
  EXPECT_NEAR(occlusionWith({{"id_inclexcl", testing::integer(-2)}}), 0.6f, 1e-6f);
  EXPECT_NEAR(occlusionWith({{"id_inclexcl", testing::integer(-3)}}), 0.3f, 1e-6f);
  EXPECT_EQ(occlusionWith({{"id_inclexcl", testing::integer(4)}}), 1.f);
  EXPECT_EQ(f.scene.calls.size(), 4u * 3u);  // two rejections and a miss per sample

  // id_nonself: label 2 does not occlude points of label 2 (this one) ...
  EXPECT_NEAR(occlusionWith({{"id_nonself", testing::integer(2)}}), 0.6f, 1e-6f);
  // ... but does occlude points of other labels.
  f.ctx.hit.label = 5;
  EXPECT_NEAR(occlusionWith({{"id_nonself", testing::integer(2)}}), 0.3f, 1e-6f);
}

// --- output modes -------------------------------------------------------------------

TEST(MibAmbOcclusion, StandardModeMixesBrightAndDarkWithTheirAlphaOrOcclusion) {
  Fixture f;
  f.scene.hits = {{0.25f, 0}};
  std::map<std::string, Arg> args{{"max_distance", testing::scalar(1.f)},  // occ = 0.25
                                  {"bright", rgba(0.8f, 0.6f, 0.4f, 1.f)},
                                  {"dark", rgba(0.1f, 0.2f, 0.3f, 0.5f)}};
  f.build(builtinShader("mib_amb_occlusion"), args);
  const Color mix(0.8f * 0.25f + 0.1f * 0.75f, 0.6f * 0.25f + 0.2f * 0.75f,
                  0.4f * 0.25f + 0.3f * 0.75f, 0.25f + 0.5f * 0.75f);
  expectColor(f.eval(), mix, 1e-6f);
  args["occlusion_in_alpha"] = flag(true);
  f.build(builtinShader("mib_amb_occlusion"), args);
  expectColor(f.eval(), Color(mix.r, mix.g, mix.b, 0.25f), 1e-6f);
}

TEST(MibAmbOcclusion, EnvironmentModeWeightsTheEnvironmentByVisibility) {
  Fixture f;
  f.scene.hits = {{0.25f, 0}};
  f.scene.env = Color(2.f, 1.f, 0.5f, 1.f);
  std::map<std::string, Arg> args{{"max_distance", testing::scalar(1.f)},
                                  {"output_mode", testing::integer(1)},
                                  {"bright", rgba(0.5f, 0.5f, 1.f, 1.f)},
                                  {"dark", rgba(0.1f, 0.f, 0.f, 0.f)}};
  f.build(builtinShader("mib_amb_occlusion"), args);
  // dark + bright * env * 0.25 (every probe's environment weighted by f = 0.25).
  expectColor(f.eval(), Color(0.1f + 0.25f, 0.125f, 0.125f, 1.f), 1e-6f);
  EXPECT_EQ(f.scene.envDirs.size(), 16u);  // looked up along each probe
  args["occlusion_in_alpha"] = flag(true);
  f.build(builtinShader("mib_amb_occlusion"), args);
  EXPECT_NEAR(f.eval().a, 0.25f, 1e-6f);
}

TEST(MibAmbOcclusion, BentNormalModesEncodeInWorldCameraAndObjectSpace) {
  Fixture f;
  // Fully occluded: no unoccluded direction, so b = N.
  f.scene.hits = {{0.5f, 0}};
  f.build(builtinShader("mib_amb_occlusion"), {{"output_mode", testing::integer(2)}});
  expectColor(f.eval(), Color(0.5f, 0.5f, 1.f, 1.f), 1e-6f);

  // Open: b = normalize(N + sum of the probe directions).
  f.scene.hits.clear();
  f.build(builtinShader("mib_amb_occlusion"), {{"output_mode", testing::integer(2)},
                                               {"spread", testing::scalar(1.f)},
                                               {"samples", testing::integer(16)},
                                               {"occlusion_in_alpha", flag(true)}});
  Color world = f.eval();
  Vec3 sum = f.ctx.hit.N;
  for (const ProbeCall& c : f.scene.calls) sum += c.dir;
  const Vec3 b = normalize(sum);
  expectColor(world, Color(0.5f * (b.x + 1.f), 0.5f * (b.y + 1.f), 0.5f * (b.z + 1.f), 1.f), 1e-6f);

  // Camera space: by worldToCamera (a rotation of 90 degrees about X here).
  f.scene.cameraMatrix.setAxisAngle(Vec3(1.f, 0.f, 0.f), kPi / 2.f);
  f.build(builtinShader("mib_amb_occlusion"), {{"output_mode", testing::integer(3)},
                                               {"spread", testing::scalar(1.f)},
                                               {"samples", testing::integer(16)}});
  EXPECT_NEAR(angleBetween(decode(f.eval()), transformDir(f.scene.cameraMatrix, b)), 0.f, 1e-3f);

  // Object space: the inverse of the object's rotation.
  Mat4 objectToWorld, worldToObject;
  objectToWorld.setAxisAngle(Vec3(0.f, 1.f, 0.f), 0.7f);
  worldToObject = objectToWorld.inverse();
  f.ctx.hit.objectToWorld = objectToWorld;
  f.ctx.hit.worldToObject = worldToObject;
  f.build(builtinShader("mib_amb_occlusion"), {{"output_mode", testing::integer(4)},
                                               {"spread", testing::scalar(1.f)},
                                               {"samples", testing::integer(16)}});
  EXPECT_NEAR(angleBetween(decode(f.eval()), transformDir(worldToObject, b)), 0.f, 1e-3f);
  // The bent_normal pass stays in world space whatever the mode.
  EXPECT_NEAR(angleBetween(decode(f.sink.get(Term::BentNormal)), b), 0.f, 1e-3f);
}

TEST(MibAmbOcclusion, WritesItsUtilityPassesOnlyAtCameraHits) {
  Fixture f;
  f.scene.hits = {{0.5f, 0}};
  f.build(builtinShader("mib_amb_occlusion"), {{"max_distance", testing::scalar(1.f)},
                                               {"output_mode", testing::integer(2)},
                                               {"bright", rgba(1.f, 0.5f, 0.f, 1.f)}});
  f.eval();
  // The standard mix with the occlusion in alpha, although the shader returns bent normals.
  expectColor(f.sink.get(Term::Occlusion), Color(0.5f, 0.25f, 0.f, 0.5f), 1e-6f);
  EXPECT_NEAR(f.sink.get(Term::BentNormal).a, 0.5f, 1e-6f);
  EXPECT_EQ(f.sink.get(Term::ReflectionOcclusion).a, 0.f);

  f.build(builtinShader("mib_amb_occlusion"),
          {{"max_distance", testing::scalar(1.f)}, {"reflective", flag(true)}});
  f.eval();
  EXPECT_NEAR(f.sink.get(Term::ReflectionOcclusion).a, 0.5f, 1e-6f);
  EXPECT_EQ(f.sink.get(Term::Occlusion).a, 0.f);
  EXPECT_EQ(f.sink.get(Term::BentNormal).a, 0.f);

  // A deeper hit (no term sink) returns its color and writes nothing.
  f.ctx.setTermSink(nullptr);
  EXPECT_NEAR(f.eval().r, 0.5f, 1e-6f);
  EXPECT_EQ(f.sink.get(Term::ReflectionOcclusion).a, 0.f);
}

// --- mib_fg_occlusion ------------------------------------------------------------------

// Counts its evaluations.
class CountingShader : public Shader {
 public:
  explicit CountingShader(Color c) : color_(c) {}
  Color eval(ShadingContext&) const override {
    ++evals;
    return color_;
  }
  mutable int evals = 0;

 private:
  Color color_;
};

TEST(MibFgOcclusion, FallbackWhenFinalGatheringIsOffElseTheGatheredOcclusion) {
  Fixture f;
  CountingShader fallback(Color(0.2f, 0.4f, 0.6f, 1.f));
  f.build(builtinShader("mib_fg_occlusion"),
          {{"result_when_fg_is_off", testing::linked(&fallback)}});
  expectColor(f.eval(), Color(0.2f, 0.4f, 0.6f, 1.f), 0.f);
  EXPECT_EQ(f.scene.gathers, 0);

  f.scene.fgEnabled = true;
  f.scene.fg = FinalGatherResult{true, Color(1.f, 1.f, 1.f, 0.f), 0.3f};
  fallback.evals = 0;
  expectColor(f.eval(), Color(0.3f, 0.3f, 0.3f, 0.3f), 0.f);
  expectColor(f.sink.get(Term::Occlusion), Color(0.3f, 0.3f, 0.3f, 0.3f), 0.f);
  EXPECT_EQ(fallback.evals, 0);  // never evaluated with final gathering on
  // A second shader at the same point reuses the gather.
  f.shader->eval(f.ctx);
  EXPECT_EQ(f.scene.gathers, 1);
  // A point that is not gathered (invalid result) reads as open.
  ShadingContext other(f.scene, SampleKey::forPixel(1, 1), 0);
  other.hit = testing::facingHit();
  f.scene.fg = FinalGatherResult{};
  EXPECT_EQ(f.shader->eval(other).r, 1.f);
}

// --- mib_bent_normal_env ------------------------------------------------------------------

TEST(MibBentNormalEnv, DecodesLooksUpAndScalesByOcclusionAndStrength) {
  Fixture f;
  f.scene.env = Color(2.f, 4.f, 8.f, 1.f);
  testing::ConstantShader envNode(Color(1.f, 1.f, 1.f, 1.f));
  // Encoded +X with occlusion 0.5 in alpha.
  const Color encoded(1.f, 0.5f, 0.5f, 0.5f);
  f.build(builtinShader("mib_bent_normal_env"),
          {{"bent_normals", rgba(encoded.r, encoded.g, encoded.b, encoded.a)},
           {"occlusion", rgba(0.5f, 1.f, 1.f, 1.f)},
           {"strength", testing::scalar(0.25f)},
           {"environment", testing::linked(&envNode)}});
  // env * occlusion * strength * alpha.
  expectColor(f.eval(), Color(2.f * 0.5f * 0.125f, 4.f * 0.125f, 8.f * 0.125f, 1.f), 1e-6f);
  ASSERT_EQ(f.scene.envDirs.size(), 1u);
  EXPECT_NEAR(angleBetween(f.scene.envDirs[0], Vec3(1.f, 0.f, 0.f)), 0.f, 1e-5f);
  EXPECT_EQ(f.scene.envShaders[0], &envNode);  // the shader's own environment

  // occlusion_in_alpha off: the alpha is ignored; no environment node: nullptr
  // (the scene falls back to the material's, then the scene's).
  f.scene.envShaders.clear();
  f.build(builtinShader("mib_bent_normal_env"), {{"bent_normals", rgba(1.f, 0.5f, 0.5f, 0.f)},
                                                 {"occlusion_in_alpha", flag(false)},
                                                 {"strength", testing::scalar(1.f)}});
  expectColor(f.eval(), Color(2.f, 4.f, 8.f, 1.f), 1e-6f);
  EXPECT_EQ(f.scene.envShaders[0], nullptr);

  f.build(builtinShader("mib_bent_normal_env"), {{"strength", testing::scalar(0.f)}});
  f.scene.envDirs.clear();
  expectColor(f.eval(), Color(0.f, 0.f, 0.f, 1.f), 0.f);
  EXPECT_TRUE(f.scene.envDirs.empty());
}

TEST(MibBentNormalEnv, CoordinateSpacesTransformTheDirectionToWorld) {
  Fixture f;
  const Color encodedZ(0.5f, 0.5f, 1.f, 1.f);  // +Z in the chosen space
  auto lookupDir = [&](int space) {
    f.build(builtinShader("mib_bent_normal_env"),
            {{"bent_normals", rgba(encodedZ.r, encodedZ.g, encodedZ.b, 1.f)},
             {"coordinate_space", testing::integer(space)},
             {"matrix", [] {
                ParamValue m = ParamValue::ofType(ParamType::Transform);
                m.matrix.setAxisAngle(Vec3(0.f, 1.f, 0.f), kPi / 2.f);
                return testing::literal(m);
              }()}});
    f.scene.envDirs.clear();
    f.eval();
    return f.scene.envDirs.at(0);
  };
  EXPECT_NEAR(angleBetween(lookupDir(0), Vec3(0.f, 0.f, 1.f)), 0.f, 1e-5f);
  EXPECT_NEAR(angleBetween(lookupDir(2), Vec3(0.f, 0.f, 1.f)), 0.f, 1e-5f);
  Mat4 m;
  m.setAxisAngle(Vec3(0.f, 1.f, 0.f), kPi / 2.f);
  EXPECT_NEAR(angleBetween(lookupDir(1), transformDir(m, Vec3(0.f, 0.f, 1.f))), 0.f, 1e-5f);
  // Camera space: back to world by the inverse of worldToCamera.
  f.scene.cameraMatrix.setAxisAngle(Vec3(1.f, 0.f, 0.f), kPi / 2.f);
  const Vec3 camZ = transformDir(f.scene.cameraMatrix.inverse(), Vec3(0.f, 0.f, 1.f));
  EXPECT_NEAR(angleBetween(lookupDir(3), camZ), 0.f, 1e-5f);
  // Object space: by the object's rotation.
  Mat4 objectToWorld, worldToObject;
  objectToWorld.setAxisAngle(Vec3(0.f, 0.f, 1.f), 0.4f);
  objectToWorld.setTranslation(Vec3(3.f, 2.f, 1.f));
  worldToObject = objectToWorld.inverse();
  f.ctx.hit.objectToWorld = objectToWorld;
  f.ctx.hit.worldToObject = worldToObject;
  EXPECT_NEAR(angleBetween(lookupDir(4), transformDir(objectToWorld, Vec3(0.f, 0.f, 1.f))), 0.f,
              1e-5f);
}

TEST(MibBentNormalEnv, MultipleEnvironmentSamplesSpreadAroundTheBentNormal) {
  Fixture f;
  f.scene.env = Color(1.f, 1.f, 1.f, 1.f);
  f.build(builtinShader("mib_bent_normal_env"), {{"bent_normals", rgba(0.5f, 0.5f, 1.f, 1.f)},
                                                 {"env_samples", testing::integer(32)},
                                                 {"samples_spread", testing::scalar(0.5f)},
                                                 {"strength", testing::scalar(1.f)}});
  expectColor(f.eval(), Color(1.f, 1.f, 1.f, 1.f), 1e-5f);  // the mean of 32 lookups
  ASSERT_EQ(f.scene.envDirs.size(), 32u);
  // Each lookup is normalize(b + u * spread) with u in [-0.5, 0.5)^3.
  float widest = 0.f;
  for (const Vec3& d : f.scene.envDirs) {
    widest = std::max(widest, angleBetween(d, Vec3(0.f, 0.f, 1.f)));
    EXPECT_NEAR(length(d), 1.f, 1e-5f);
  }
  EXPECT_GT(widest, 0.1f);
  EXPECT_LT(widest, std::atan(0.25f * std::sqrt(2.f) / 0.75f) + 1e-4f);

  // No spread: every lookup along b.
  f.build(builtinShader("mib_bent_normal_env"),
          {{"bent_normals", rgba(0.5f, 0.5f, 1.f, 1.f)}, {"env_samples", testing::integer(8)}});
  f.scene.envDirs.clear();
  f.eval();
  for (const Vec3& d : f.scene.envDirs)
    EXPECT_NEAR(angleBetween(d, Vec3(0.f, 0.f, 1.f)), 0.f, 1e-5f);
}

}  // namespace
}  // namespace pf
