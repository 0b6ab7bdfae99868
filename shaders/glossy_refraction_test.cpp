// mib_glossy_refraction: ior 1 reproduces what lies behind, a slab shifts the
// view by Snell's law, deep_material fading, back_material with and without
// the reversed normal, total internal reflection skipping samples, the
// direction-perturbing mode, and the pass split.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "shaders/glossy_sampling.h"
#include "shaders/registry.h"
#include "shaders/testing/glossy_test_support.h"
#include "shaders/testing/mock_scene.h"

namespace pf {
namespace {

using nlohmann::json;
using testing::layerNamed;
using testing::pixelOf;
using testing::renderTestScene;

constexpr float kPiF = 3.14159265358979f;

RenderJobResult render(const json& scene) {
  return renderTestScene(scene.dump());
}

json clearGlass(float ior, int samples = 0) {
  return {{"refraction_color", {1, 1, 1}},
          {"refraction_base_weight", 1},
          {"refraction_edge_weight", 1},
          {"ior", ior},
          {"samples", samples},
          {"u_spread", 0},
          {"v_spread", 0}};
}

// A perspective view of a lit wall with the lat-long environment around it,
// optionally through a glass quad with `glass` parameters.
json backgroundScene(bool withGlass, json glass) {
  json scene = {
      {"options", {{"width", 16}, {"height", 12}, {"samples", 2}}},
      {"camera", {{"eye", {0, 0, 4}}, {"target", {0, 0, 0}}, {"fov", 50}}},
      {"environment", {{"type", "latlong"}, {"file", PASSFORGE_SHARED_DIR "/envmaps/studio.exr"}}},
      {"lights",
       {{{"name", "key"}, {"type", "point"}, {"position", {1, 2, 3}}, {"shadows", false}}}},
      {"shaders",
       {{{"name", "wall"},
         {"type", "mib_illum_phong"},
         {"params",
          {{"ambience", {1, 1, 1}},
           {"ambient", {0.02, 0.02, 0.02}},
           {"diffuse", {0.7, 0.5, 0.3}},
           {"specular", {0.3, 0.3, 0.3}},
           {"exponent", 20},
           {"mode", 4}}}},
        {{"name", "glass"}, {"type", "mib_glossy_refraction"}, {"params", glass}}}},
      {"materials",
       {{{"name", "wall"}, {"surface", "wall"}}, {{"name", "glass"}, {"surface", "glass"}}}},
      {"objects", {{{"name", "quad"}, {"type", "quad"}, {"size", {1, 1}}}}},
      {"instances",
       {{{"name", "wall"},
         {"object", "quad"},
         {"material", "wall"},
         {"transform", {{"scale", 2}, {"rotate", {90, 0, 0}}, {"translate", {-0.6, 0, -1}}}}}}},
      {"outputs", {{"passes", {"beauty", "lighting"}}}},
  };
  if (withGlass)
    scene["instances"].push_back(
        {{"name", "glass"},
         {"object", "quad"},
         {"material", "glass"},
         {"transform", {{"scale", 2.5}, {"rotate", {90, 0, 0}}, {"translate", {0, 0, 1}}}}});
  return scene;
}

TEST(GlossyRefractionImage, IorOneWithoutSpreadReproducesTheBackground) {
  testing::useTemporaryTextureCache();
  RenderJobResult bare = render(backgroundScene(false, clearGlass(1.f)));
  RenderJobResult glass = render(backgroundScene(true, clearGlass(1.f)));
  const ImageLayer& a = layerNamed(bare.image, "beauty");
  const ImageLayer& b = layerNamed(glass.image, "beauty");
  int throughGlass = 0, sawWall = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      size_t i = (static_cast<size_t>(y) * 16 + x) * 4;
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(b.pixels[i + c], a.pixels[i + c], 2e-5f * std::max(1.f, a.pixels[i + c]))
            << x << "," << y;
      Color refr = pixelOf(glass.image, "glossy_refraction", x, y);
      if (!refr.isBlack()) ++throughGlass;
      if (!pixelOf(bare.image, "diffuse", x, y).isBlack()) ++sawWall;
    }
  EXPECT_GT(throughGlass, 100);  // most of the view is behind the glass
  EXPECT_GT(sawWall, 20);        // and it holds both the wall and the environment
  EXPECT_TRUE(pixelOf(glass.image, "diffuse", 8, 6).isBlack());  // the wall is in the glass pass
}

// An orthographic view at `angle` degrees from the Z axis through a slab of
// thickness `thickness` (faces at z = +-thickness/2) onto a backdrop at z = -2
// that shows its own position.
json slabScene(bool withSlab, float angleDegrees, float thickness, float ior) {
  float a = angleDegrees * kPiF / 180.f;
  json scene = {
      {"options", {{"width", 5}, {"height", 5}, {"samples", 1}}},
      {"camera",
       {{"projection", "orthographic"},
        {"eye", {-3 * std::sin(a), 0, 3 * std::cos(a)}},
        {"target", {0, 0, 0}},
        {"ortho_height", 0.5}}},
      {"shaders",
       {{{"name", "position"}, {"type", "test_position"}},
        {{"name", "glass"}, {"type", "mib_glossy_refraction"}, {"params", clearGlass(ior)}}}},
      {"materials",
       {{{"name", "position"}, {"surface", "position"}},
        {{"name", "glass"}, {"surface", "glass"}}}},
      {"objects",
       {{{"name", "backdrop"}, {"type", "quad"}, {"size", {20, 20}}},
        {{"name", "slab"}, {"type", "box"}, {"box_size", {20, 20, thickness}}}}},
      {"instances",
       {{{"name", "backdrop"},
         {"object", "backdrop"},
         {"material", "position"},
         {"transform", {{"rotate", {90, 0, 0}}, {"translate", {0, 0, -2}}}}}}},
      {"outputs", {{"passes", {"beauty", "lighting"}}}},
  };
  if (withSlab)
    scene["instances"].push_back({{"name", "slab"}, {"object", "slab"}, {"material", "glass"}});
  return scene;
}

TEST(GlossyRefractionImage, SlabOffsetMatchesSnellsLaw) {
  const float thickness = 0.5f;
  for (float angle : {20.f, 45.f}) {
    for (float ior : {1.33f, 1.5f}) {
      RenderJobResult bare = render(slabScene(false, angle, thickness, ior));
      RenderJobResult slab = render(slabScene(true, angle, thickness, ior));
      float theta = angle * kPiF / 180.f;
      float inside = std::asin(std::sin(theta) / ior);
      // Inside the slab the ray advances tan(inside) per unit depth instead of tan(theta).
      float expectedShift = thickness * (std::tan(inside) - std::tan(theta));
      for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x) {
          Color direct = pixelOf(bare.image, "emission", x, y);
          Color through = pixelOf(slab.image, "glossy_refraction", x, y);
          EXPECT_NEAR(through.r - direct.r, expectedShift, 2e-4f) << angle << " " << ior;
          EXPECT_NEAR(through.g, direct.g, 2e-4f);  // no vertical shift
          EXPECT_NEAR(through.b, -2.f, 1e-4f);      // the backdrop plane
        }
    }
  }
}

// Refractive floor at y = 0 seen from straight above; an emitting plane 1 unit
// below it (or nothing).
json deepScene(float maxDistance, float falloff, bool withFloor) {
  json glass = clearGlass(1.f);
  glass["refraction_color"] = {1, 0.5, 0.25};
  glass["max_distance"] = maxDistance;
  glass["falloff"] = falloff;
  glass["deep_material"] = "deep";
  json scene = {
      {"options", {{"width", 4}, {"height", 4}, {"samples", 1}}},
      {"camera",
       {{"projection", "orthographic"},
        {"eye", {0, 1, 0}},
        {"target", {0, 0, 0}},
        {"up", {0, 0, -1}},
        {"ortho_height", 0.2}}},
      {"environment", {{"type", "constant"}, {"color", {0.3, 0.3, 0.3}}}},
      {"shaders",
       {{{"name", "floor"}, {"type", "test_emit_color"}, {"params", {{"color", {2, 2, 2}}}}},
        {{"name", "deep"}, {"type", "test_emit_color"}, {"params", {{"color", {0.1, 0.4, 0.8}}}}},
        {{"name", "glass"}, {"type", "mib_glossy_refraction"}, {"params", glass}}}},
      {"materials",
       {{{"name", "floor"}, {"surface", "floor"}}, {{"name", "glass"}, {"surface", "glass"}}}},
      {"objects", {{{"name", "quad"}, {"type", "quad"}, {"size", {50, 50}}}}},
      {"instances", {{{"name", "glass"}, {"object", "quad"}, {"material", "glass"}}}},
      {"outputs", {{"passes", {"beauty", "lighting"}}}},
  };
  if (withFloor)
    scene["instances"].push_back({{"name", "floor"},
                                  {"object", "quad"},
                                  {"material", "floor"},
                                  {"transform", {{"translate", {0, -1, 0}}}}});
  return scene;
}

TEST(GlossyRefractionImage, DeepMaterialFadesInWithDistance) {
  const Color floor(2.f, 2.f, 2.f), deep(0.1f, 0.4f, 0.8f), tint(1.f, 0.5f, 0.25f);
  struct Case {
    float maxDistance, falloff, fade;
    bool withFloor;
  };
  for (const Case& c : {Case{2.f, 2.f, 0.25f, true}, Case{4.f, 1.f, 0.75f, true},
                        Case{3.f, -1.f, 4.f / 9.f, true},  // falloff <= 0 means 2
                        Case{0.5f, 2.f, 0.f, true},        // the floor is out of reach
                        Case{2.f, 2.f, 0.f, false}}) {     // a miss: all deep material
    RenderJobResult r = render(deepScene(c.maxDistance, c.falloff, c.withFloor));
    Color expected = (floor * c.fade + deep * (1.f - c.fade)) * tint;
    Color got = pixelOf(r.image, "glossy_refraction", 2, 2);
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(got[ch], expected[ch], 1e-4f) << "max_distance " << c.maxDistance;
    // The deep material is part of the refraction pass, not of emission.
    EXPECT_TRUE(pixelOf(r.image, "emission", 2, 2).isBlack());
  }
  // max_distance 0: no deep material, the floor as it is; a miss sees the environment.
  Color unlimited = pixelOf(render(deepScene(0.f, 2.f, true)).image, "glossy_refraction", 1, 1);
  EXPECT_NEAR(unlimited.r, 2.f, 1e-5f);
  Color open = pixelOf(render(deepScene(0.f, 2.f, false)).image, "glossy_refraction", 1, 1);
  EXPECT_NEAR(open.r, 0.3f, 1e-5f);
  EXPECT_NEAR(open.b, 0.3f * 0.25f, 1e-5f);
}

// The camera inside a sphere whose back material is lit by a light outside.
json insideSphereScene(bool reverse) {
  return {
      {"options", {{"width", 4}, {"height", 4}, {"samples", 1}}},
      {"camera", {{"eye", {0, 0, 0}}, {"target", {0, 0, -1}}, {"fov", 20}}},
      {"lights",
       {{{"name", "outside"}, {"type", "point"}, {"position", {0, 0, -10}}, {"shadows", false}}}},
      {"shaders",
       {{{"name", "inside"},
         {"type", "mib_illum_lambert"},
         {"params", {{"diffuse", {0.5, 0.5, 0.5}}, {"mode", 4}}}},
        {{"name", "glass"},
         {"type", "mib_glossy_refraction"},
         {"params",
          {{"refraction_color", {1, 1, 1}},
           {"back_material", "inside"},
           {"render_reverse_of_back_material", reverse}}}}}},
      {"materials", {{{"name", "glass"}, {"surface", "glass"}}}},
      {"objects", {{{"name", "ball"}, {"type", "sphere"}, {"radius", 2}}}},
      {"instances", {{{"name", "ball"}, {"object", "ball"}, {"material", "glass"}}}},
      {"outputs", {{"passes", {"beauty", "lighting"}}}},
  };
}

TEST(GlossyRefractionImage, BackMaterialShadesBackFacesWithOptionalReversedNormal) {
  // Facing the inside, the normal points away from the light: no diffuse light.
  RenderJobResult plain = render(insideSphereScene(false));
  // Reversed, the outside normal faces the light (translucency).
  RenderJobResult reversed = render(insideSphereScene(true));
  Color d0 = pixelOf(plain.image, "diffuse", 2, 2);
  Color d1 = pixelOf(reversed.image, "diffuse", 2, 2);
  EXPECT_TRUE(d0.isBlack());
  // Lambert: 0.5 x dot(N, L) x light (1 at distance 8 without falloff), N ~ L.
  EXPECT_NEAR(d1.r, 0.5f, 0.01f);
  // The back material replaces the refraction: no refraction rays, no glossy pass.
  EXPECT_EQ(reversed.stats.rays[static_cast<size_t>(RayKind::Refraction)], 0u);
  EXPECT_TRUE(pixelOf(reversed.image, "glossy_refraction", 2, 2).isBlack());
}

// --- shader level: a scene whose every trace hits a fixed color at a fixed distance.

class TracingScene : public testing::MockScene {
 public:
  Color hitColor{0.5f, 0.25f, 1.f, 1.f};
  float hitDistance = 1.f;
  mutable int traces = 0;
  mutable std::vector<Vec3> directions;
  TraceResult trace(const ShadingContext&, const Vec3& dir, RayKind, float,
                    uint64_t) const override {
    ++traces;
    directions.push_back(dir);
    return TraceResult{true, hitDistance, hitColor};
  }
};

// Records the normal it was evaluated with.
class NormalProbe final : public Shader {
 public:
  mutable Vec3 seen{0.f};
  mutable int evals = 0;
  Color eval(ShadingContext& ctx) const override {
    seen = ctx.hit.N;
    ++evals;
    return Color(0.1f, 0.2f, 0.3f, 1.f);
  }
};

// A hit on the inside of a surface (back side), the ray arriving at `degrees` from the normal.
SurfacePoint backsideHit(float degrees) {
  float a = degrees * kPiF / 180.f;
  SurfacePoint p = testing::facingHit();
  p.I = Vec3(std::sin(a), 0.f, -std::cos(a));
  p.dotNd = dot(p.I, p.N);
  p.backside = true;
  return p;
}

std::unique_ptr<Shader> refraction(const std::map<std::string, testing::Arg>& args) {
  const ShaderType& type = builtinShader("mib_glossy_refraction");
  auto s = type.create(testing::makeInputs(type, args, "glass"), ShaderBuildContext{});
  s->setIdentity("glass", 77);
  return s;
}

TEST(GlossyRefraction, TotalInternalReflectionSamplesAreSkipped) {
  TracingScene scene;
  std::map<std::string, testing::Arg> args = {{"refraction_color", testing::color(1, 1, 1)},
                                              {"refraction_base_weight", testing::scalar(1)},
                                              {"refraction_edge_weight", testing::scalar(1)},
                                              {"ior", testing::scalar(1.5f)},
                                              {"samples", testing::integer(0)}};
  // Inside glass (ior 1.5 inverted on the back side) at 60 degrees: beyond the
  // critical angle (41.8 degrees), the one ray is total internal reflection.
  {
    auto glass = refraction(args);
    ShadingContext ctx(scene, SampleKey{3}, 0);
    ctx.hit = backsideHit(60.f);
    Color c = glass->eval(ctx);
    EXPECT_EQ(scene.traces, 0);
    EXPECT_TRUE(c.isBlack());
  }
  // Just below the critical angle with spread: some perturbed normals give total
  // internal reflection; they are skipped, not counted, so the mean of the others
  // is the full hit color.
  args["samples"] = testing::integer(64);
  args["u_spread"] = testing::scalar(0.5f);
  args["v_spread"] = testing::scalar(0.5f);
  auto glass = refraction(args);
  ShadingContext ctx(scene, SampleKey{3}, 0);
  ctx.hit = backsideHit(38.f);
  scene.traces = 0;
  Color c = glass->eval(ctx);
  EXPECT_GT(scene.traces, 8);
  EXPECT_LT(scene.traces, 56);
  EXPECT_NEAR(c.r, 0.5f, 1e-5f);
  EXPECT_NEAR(c.g, 0.25f, 1e-5f);
  EXPECT_NEAR(c.b, 1.f, 1e-5f);
  // Every traced direction leaves the glass (into the side the normal faces away from).
  for (const Vec3& d : scene.directions) EXPECT_LT(dot(d, ctx.hit.Ng), 0.f);
}

TEST(GlossyRefraction, BackMaterialGetsTheNormalFlippedOnlyWhenReversed) {
  TracingScene scene;
  NormalProbe probe;
  for (bool reverse : {false, true}) {
    auto glass = refraction(
        {{"refraction_color", testing::color(1, 1, 1)},
         {"back_material", testing::linked(&probe)},
         {"render_reverse_of_back_material", testing::literal(ParamValue::ofBoolean(reverse))}});
    ShadingContext ctx(scene, SampleKey{5}, 0);
    ctx.hit = backsideHit(10.f);
    scene.traces = 0;
    Color c = glass->eval(ctx);
    EXPECT_EQ(scene.traces, 0);  // no refraction on the back side
    EXPECT_FLOAT_EQ(c.g, 0.2f);  // the back material's result as it is
    Vec3 expected = reverse ? -ctx.hit.N : ctx.hit.N;
    EXPECT_NEAR(dot(probe.seen, expected), 1.f, 1e-6f) << reverse;
  }
  // Front side: the back material is not used.
  auto glass = refraction(
      {{"refraction_color", testing::color(1, 1, 1)}, {"back_material", testing::linked(&probe)}});
  ShadingContext ctx(scene, SampleKey{5}, 0);
  ctx.hit = testing::facingHit();
  probe.evals = 0;
  glass->eval(ctx);
  EXPECT_EQ(probe.evals, 0);
  EXPECT_EQ(scene.traces, 16);
}

TEST(GlossyRefraction, IorZeroPerturbsTheDirectionAroundTheRay) {
  TracingScene scene;
  auto glass = refraction({{"refraction_color", testing::color(1, 1, 1)},
                           {"ior", testing::scalar(0.f)},
                           {"samples", testing::integer(32)},
                           {"u_spread", testing::scalar(0.2f)},
                           {"v_spread", testing::scalar(0.2f)}});
  ShadingContext ctx(scene, SampleKey{9}, 0);
  ctx.hit = testing::facingHit();
  ctx.hit.I = normalize(Vec3(0.3f, 0.f, -1.f));
  ctx.hit.dotNd = dot(ctx.hit.I, ctx.hit.N);
  glass->eval(ctx);
  ASSERT_EQ(scene.traces, 32);
  Vec3 mean(0.f);
  float maxAngle = 0.f;
  for (const Vec3& d : scene.directions) {
    mean += d;
    maxAngle = std::max(maxAngle, std::acos(std::min(1.f, dot(d, ctx.hit.I))));
  }
  // Centered on the incoming direction (not bent toward the normal), within
  // asin(0.2) of it (the offset is at most 0.2 long).
  EXPECT_GT(dot(normalize(mean), ctx.hit.I), 0.999f);
  EXPECT_LE(maxAngle, std::asin(0.2f) + 1e-4f);
  EXPECT_GT(maxAngle, 0.1f);
}

TEST(GlossyRefraction, DispersionTintsTheRefractedSamples) {
  TracingScene scene;
  scene.hitColor = Color(1.f, 1.f, 1.f, 1.f);
  ParamValue spectrum = ParamValue::ofType(ParamType::ColorArray);
  spectrum.colors = {Color(0.f, 1.f, 0.f), Color(0.f, 1.f, 0.f)};
  auto glass = refraction({{"refraction_color", testing::color(1, 1, 1)},
                           {"refraction_base_weight", testing::scalar(1)},
                           {"refraction_edge_weight", testing::scalar(1)},
                           {"ior", testing::scalar(1.3f)},
                           {"samples", testing::integer(8)},
                           {"u_spread", testing::scalar(0.1f)},
                           {"v_spread", testing::scalar(0.1f)},
                           {"dispersion", testing::scalar(0.75f)},
                           {"spectrum", testing::literal(spectrum)}});
  ShadingContext ctx(scene, SampleKey{11}, 0);
  ctx.hit = testing::facingHit();
  Color c = glass->eval(ctx);
  EXPECT_NEAR(c.r, 0.25f, 1e-5f);  // spectrum x 0.75 + 0.25
  EXPECT_NEAR(c.g, 1.f, 1e-5f);
  EXPECT_NEAR(c.b, 0.25f, 1e-5f);
}

}  // namespace
}  // namespace pf
