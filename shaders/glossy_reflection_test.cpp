// mib_glossy_reflection in rendered images: the mirror against the edge-weight
// formula, max_distance/falloff against the fade formula, single vs per-sample
// environment lookups, anisotropy along the given axis, dispersion colors,
// nesting and trace-depth rules, and the pass split (beauty = sum of passes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "passes/pass_registry.h"
#include "shaders/testing/glossy_test_support.h"

namespace pf {
namespace {

using nlohmann::json;
using testing::layerNamed;
using testing::pixelOf;
using testing::renderTestScene;

constexpr float kPiF = 3.14159265358979f;

// The edge formula written out: weight at dot(I, N) = -cos(incidence).
float expectedWeight(float incidenceDegrees, float base, float edge, float edgeFactor) {
  float dotNd = -std::cos(incidenceDegrees * kPiF / 180.f);
  float e = std::pow(1.f + dotNd, edgeFactor);
  return edge * e + base * (1.f - e);
}

void expectColorNear(const Color& a, const Color& b, float relTol, const std::string& what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(a[c], b[c], relTol * std::max(1e-3f, std::abs(b[c]))) << what << " channel " << c;
}

// A 100x100 quad at y = 0 facing +Y with material "glossy", seen by an
// orthographic camera whose rays arrive at `incidence` degrees from the normal.
json planeScene(float incidenceDegrees, json glossyParams) {
  float a = incidenceDegrees * kPiF / 180.f;
  json eye = {0.f, 0.5f * std::cos(a), 0.5f * std::sin(a)};
  json up = incidenceDegrees < 1.f ? json{0, 0, -1} : json{0, 1, 0};
  return {
      {"options", {{"width", 6}, {"height", 6}, {"samples", 1}}},
      {"camera",
       {{"projection", "orthographic"},
        {"eye", eye},
        {"target", {0, 0, 0}},
        {"up", up},
        {"ortho_height", 0.2}}},
      {"environment", {{"type", "constant"}, {"color", {0.2, 0.4, 0.8}}}},
      {"shaders",
       {{{"name", "base"},
         {"type", "mib_illum_phong"},
         {"params", {{"ambience", {1, 1, 1}}, {"ambient", {0.05, 0.1, 0.15}}, {"mode", 4}}}},
        {{"name", "glossy"}, {"type", "mib_glossy_reflection"}, {"params", glossyParams}}}},
      {"materials", {{{"name", "glossy"}, {"surface", "glossy"}}}},
      {"objects", {{{"name", "plane"}, {"type", "quad"}, {"size", {100, 100}}}}},
      {"instances", {{{"name", "plane"}, {"object", "plane"}, {"material", "glossy"}}}},
      {"outputs", {{"passes", {"beauty", "lighting"}}}},
  };
}

json mirrorParams(bool singleEnvSample) {
  return {{"base_material", "base"},
          {"reflection_color", {1, 1, 1}},
          {"environment_color", {0.5, 1, 2}},
          {"reflection_base_weight", 0.3},
          {"reflection_edge_weight", 0.9},
          {"edge_factor", 3},
          {"samples", 0},
          {"single_env_sample", singleEnvSample}};
}

RenderJobResult render(const json& scene) {
  return renderTestScene(scene.dump());
}

// Every pixel's lighting passes add up to beauty bit for bit.
void expectBeautyIsSumOfLightingPasses(const RenderImage& image) {
  const ImageLayer& beauty = layerNamed(image, "beauty");
  std::vector<const ImageLayer*> lighting;
  for (const ImageLayer& l : image.layers)
    if (l.passClass == PassClass::Lighting) lighting.push_back(&l);
  ASSERT_EQ(lighting.size(), lightingPassNamesInSumOrder().size());
  for (size_t p = 0; p < beauty.pixels.size() / 4; ++p)
    for (int c = 0; c < 3; ++c) {
      float sum = lighting[0]->pixels[p * 3 + c];
      for (size_t i = 1; i < lighting.size(); ++i) sum += lighting[i]->pixels[p * 3 + c];
      ASSERT_EQ(sum, beauty.pixels[p * 4 + c]) << "pixel " << p;
    }
}

TEST(GlossyReflectionImage, MirrorAtNormalIncidenceAddsEnvTimesColorTimesBaseWeight) {
  for (bool single : {true, false}) {
    RenderJobResult r = render(planeScene(0.f, mirrorParams(single)));
    // glossy_reflection = environment_color x env x base weight; the base keeps its ambient.
    Color expected(0.5f * 0.2f * 0.3f, 1.f * 0.4f * 0.3f, 2.f * 0.8f * 0.3f);
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 6; ++x) {
        expectColorNear(pixelOf(r.image, "glossy_reflection", x, y), expected, 1e-5f, "glossy");
        expectColorNear(pixelOf(r.image, "ambient", x, y), Color(0.05f, 0.1f, 0.15f), 1e-6f,
                        "ambient");
        EXPECT_TRUE(pixelOf(r.image, "emission", x, y).isBlack());
      }
    Color beauty = pixelOf(r.image, "beauty", 3, 3);
    expectColorNear(beauty, expected + Color(0.05f, 0.1f, 0.15f), 1e-5f, "beauty");
    expectBeautyIsSumOfLightingPasses(r.image);
  }
}

TEST(GlossyReflectionImage, MirrorWeightFollowsTheEdgeFormulaTowardGrazing) {
  float previous = 0.f;
  for (float incidence : {30.f, 60.f, 75.f, 85.f}) {
    RenderJobResult r = render(planeScene(incidence, mirrorParams(true)));
    float w = expectedWeight(incidence, 0.3f, 0.9f, 3.f);
    Color expected(0.1f * w, 0.4f * w, 1.6f * w);
    expectColorNear(pixelOf(r.image, "glossy_reflection", 2, 3), expected, 2e-4f,
                    "incidence " + std::to_string(incidence));
    EXPECT_GT(w, previous);
    previous = w;
  }
  EXPECT_GT(previous, 0.7f);  // near the edge weight 0.9 at 85 degrees
}

// A mirror at y = 0 facing an emitting wall at y = 1: reflection rays hit it at t = 1.
json wallScene(json glossyParams, int maxReflectionDepth = 2) {
  json scene = planeScene(0.f, glossyParams);
  scene["options"]["max_reflection_depth"] = maxReflectionDepth;
  scene["shaders"].push_back(
      {{"name", "wall"}, {"type", "test_emit_color"}, {"params", {{"color", {2, 1, 0.5}}}}});
  scene["materials"].push_back({{"name", "wall"}, {"surface", "wall"}});
  scene["instances"].push_back({{"name", "wall"},
                                {"object", "plane"},
                                {"material", "wall"},
                                {"transform", {{"translate", {0, 1, 0}}}}});
  return scene;
}

json fadeParams(float maxDistance, float falloff, bool single) {
  return {{"reflection_color", {1, 0.5, 0.25}},
          {"environment_color", {1, 1, 1}},
          {"reflection_base_weight", 0.7},
          {"reflection_edge_weight", 0.7},
          {"samples", 0},
          {"max_distance", maxDistance},
          {"falloff", falloff},
          {"single_env_sample", single}};
}

TEST(GlossyReflectionImage, MaxDistanceFadesTheWallToTheEnvironment) {
  const Color wall(2.f * 1.f, 1.f * 0.5f, 0.5f * 0.25f);  // wall x reflection_color
  const Color env(0.2f, 0.4f, 0.8f);                      // x environment_color (1)
  struct Case {
    float maxDistance, falloff, fade;  // fade = (1 - 1 / maxDistance)^falloff
  };
  for (const Case& c : {Case{2.f, 2.f, 0.25f}, Case{4.f, 3.f, 0.421875f},
                        Case{1.5f, 0.f, 1.f / 9.f},  // falloff <= 0 means 2
                        Case{0.8f, 2.f, 0.f},        // the wall is out of reach
                        Case{0.f, 2.f, 1.f}}) {      // unlimited: the wall as it is
    for (bool single : {true, false}) {
      RenderJobResult r = render(wallScene(fadeParams(c.maxDistance, c.falloff, single)));
      Color expected = (wall * c.fade + env * (1.f - c.fade)) * 0.7f;
      expectColorNear(
          pixelOf(r.image, "glossy_reflection", 3, 3), expected, 1e-4f,
          "max_distance " + std::to_string(c.maxDistance) + (single ? " single" : " per-sample"));
    }
  }
}

TEST(GlossyReflectionImage, TraceDepthZeroEndsWithTheEnvironment) {
  RenderJobResult r = render(wallScene(fadeParams(0.f, 2.f, true), /*maxReflectionDepth=*/0));
  expectColorNear(pixelOf(r.image, "glossy_reflection", 3, 3), Color(0.2f, 0.4f, 0.8f) * 0.7f,
                  1e-5f, "depth 0");
  EXPECT_EQ(r.stats.rays[static_cast<size_t>(RayKind::Reflection)], 0u);
}

TEST(GlossyReflectionImage, SingleEnvSampleAndPerSampleGiveTheSameMean) {
  // Glossy samples with varying per-sample weights (30 degrees incidence, edge
  // weighting), partly fading against the wall: under a constant environment
  // both modes must agree.
  for (bool wall : {false, true}) {
    std::vector<Color> means;
    for (bool single : {true, false}) {
      json params = {{"reflection_color", {1, 1, 1}},
                     {"environment_color", {1, 0.5, 2}},
                     {"samples", 16},
                     {"u_spread", 0.3},
                     {"v_spread", 0.3},
                     {"max_distance", 3},
                     {"single_env_sample", single}};
      json scene = wall ? wallScene(params) : planeScene(30.f, params);
      RenderJobResult r = render(scene);
      Color sum;
      for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6; ++x) sum += pixelOf(r.image, "glossy_reflection", x, y);
      means.push_back(sum / 36.f);
    }
    EXPECT_GT(means[0].b, 0.05f);
    expectColorNear(means[0], means[1], 1e-5f, wall ? "with wall" : "open");
  }
}

// Second moments of the glossy pass around its centroid, in pixels squared.
struct Spread {
  double xx = 0, yy = 0, total = 0;
};
Spread spreadOf(const RenderImage& image) {
  const int w = image.dataWindow.width(), h = image.dataWindow.height();
  double sx = 0, sy = 0, s = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double v = pixelOf(image, "glossy_reflection", x, y).average();
      s += v;
      sx += v * x;
      sy += v * y;
    }
  Spread out;
  out.total = s;
  double cx = sx / s, cy = sy / s;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double v = pixelOf(image, "glossy_reflection", x, y).average();
      out.xx += v * (x - cx) * (x - cx) / s;
      out.yy += v * (y - cy) * (y - cy) / s;
    }
  return out;
}

// A glossy floor seen from straight above (image x = world +X, image y =
// world +Z) reflecting a small emitting ball 1 unit above it; black environment.
json highlightScene(json glossyParams) {
  json scene = planeScene(0.f, glossyParams);
  scene["options"]["width"] = 48;
  scene["options"]["height"] = 48;
  scene["camera"]["ortho_height"] = 2.4;
  scene["environment"] = {{"type", "none"}};
  scene["shaders"].push_back(
      {{"name", "ball"}, {"type", "test_emit_color"}, {"params", {{"color", {1, 1, 1}}}}});
  scene["materials"].push_back({{"name", "ball"}, {"surface", "ball"}});
  scene["objects"].push_back({{"name", "ball"}, {"type", "sphere"}, {"radius", 0.08}});
  scene["instances"].push_back({{"name", "ball"},
                                {"object", "ball"},
                                {"material", "ball"},
                                {"transform", {{"translate", {0, 1, 0}}}}});
  return scene;
}

json anisoParams(float uSpread, float vSpread, json uAxis) {
  return {{"reflection_color", {1, 1, 1}}, {"samples", 64},   {"u_spread", uSpread},
          {"v_spread", vSpread},           {"u_axis", uAxis}, {"reflection_base_weight", 1},
          {"reflection_edge_weight", 1}};
}

TEST(GlossyReflectionImage, AnisotropicSpreadsStretchTheHighlightAlongTheAxis) {
  Spread alongX = spreadOf(render(highlightScene(anisoParams(0.4f, 0.08f, {1, 0, 0}))).image);
  Spread alongZ = spreadOf(render(highlightScene(anisoParams(0.4f, 0.08f, {0, 0, 1}))).image);
  Spread iso = spreadOf(render(highlightScene(anisoParams(0.25f, 0.25f, {0, 0, 0}))).image);
  ASSERT_GT(alongX.total, 0.5);
  EXPECT_GT(alongX.xx, 4.0 * alongX.yy);  // stretched along world X = image x
  EXPECT_GT(alongZ.yy, 4.0 * alongZ.xx);  // stretched along world Z = image y
  EXPECT_NEAR(iso.xx / iso.yy, 1.0, 0.2);
  // Without u_axis the quad's dP/du (+X) is the u direction.
  Spread derivative = spreadOf(render(highlightScene(anisoParams(0.4f, 0.08f, {0, 0, 0}))).image);
  EXPECT_GT(derivative.xx, 4.0 * derivative.yy);
}

json dispersionParams(float dispersion, json spectrum, int samples) {
  json p = {{"reflection_color", {1, 1, 1}},
            {"environment_color", {1, 1, 1}},
            {"reflection_base_weight", 1},
            {"reflection_edge_weight", 1},
            {"samples", samples},
            {"u_spread", 0.2},
            {"v_spread", 0.2},
            {"dispersion", dispersion}};
  if (!spectrum.is_null()) p["spectrum"] = spectrum;
  return p;
}

TEST(GlossyReflectionImage, DispersionTintsSamplesWithTheSpectrumColors) {
  auto center = [](const json& params) {
    json scene = planeScene(0.f, params);
    scene["environment"]["color"] = {1, 1, 1};
    return pixelOf(render(scene).image, "glossy_reflection", 3, 3);
  };
  // A one-color spectrum: every sample is tinted by it.
  expectColorNear(center(dispersionParams(1.f, {{1, 0, 0}, {1, 0, 0}}, 16)), Color(1, 0, 0), 1e-5f,
                  "red spectrum");
  expectColorNear(center(dispersionParams(0.5f, {{1, 0, 0}, {1, 0, 0}}, 16)), Color(1, 0.5f, 0.5f),
                  1e-5f, "half dispersion");
  // Red to blue: t = du dv + 0.5 averages to 1/2 over the disc.
  Color mix = center(dispersionParams(1.f, {{1, 0, 0}, {0, 0, 1}}, 256));
  EXPECT_EQ(mix.g, 0.f);
  EXPECT_NEAR(mix.r, 0.5f, 0.02f);
  EXPECT_NEAR(mix.b, 0.5f, 0.02f);
  EXPECT_NEAR(mix.r + mix.b, 1.f, 1e-5f);
  // Samples are tinted by where they fall on the disc (t = du dv + 0.5): in a
  // blurred highlight, red (t < 1/2) and blue (t > 1/2) lie on opposite diagonals.
  json params = anisoParams(0.25f, 0.25f, {0, 0, 0});
  params["dispersion"] = 1;
  params["spectrum"] = {{1, 0, 0}, {0, 0, 1}};
  RenderJobResult highlight = render(highlightScene(params));
  double cx = 0, cy = 0, total = 0, redXY = 0, blueXY = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      Color c = pixelOf(highlight.image, "glossy_reflection", x, y);
      total += c.r + c.b;
      cx += (c.r + c.b) * x;
      cy += (c.r + c.b) * y;
      EXPECT_EQ(c.g, 0.f);
    }
  cx /= total;
  cy /= total;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      Color c = pixelOf(highlight.image, "glossy_reflection", x, y);
      redXY += c.r * (x - cx) * (y - cy);
      blueXY += c.b * (x - cx) * (y - cy);
    }
  EXPECT_LT(redXY * blueXY, 0.0) << redXY << " " << blueXY;
  EXPECT_GT(std::abs(redXY), 0.05 * total);
  // The mirror (du = dv = 0) takes the middle of the default spectrum:
  // halfway between white and (0.5, 1, 1).
  expectColorNear(center(dispersionParams(1.f, json(), 0)), Color(0.75f, 1.f, 1.f), 1e-5f,
                  "default spectrum");
}

// Two facing glossy planes (a floor and a ceiling 1 unit above it).
json facingPlanes(int floorSamples, int maxDepth) {
  json params = {{"reflection_color", {1, 1, 1}}, {"samples", floorSamples}};
  json scene = planeScene(0.f, params);
  scene["options"]["max_reflection_depth"] = maxDepth;
  scene["shaders"].push_back({{"name", "ceiling"},
                              {"type", "mib_glossy_reflection"},
                              {"params", {{"reflection_color", {1, 1, 1}}, {"samples", 8}}}});
  scene["materials"].push_back({{"name", "ceiling"}, {"surface", "ceiling"}});
  scene["instances"].push_back(
      {{"name", "ceiling"},
       {"object", "plane"},
       {"material", "ceiling"},
       {"transform", {{"rotate", {180, 0, 0}}, {"translate", {0, 1, 0}}}}});
  return scene;
}

TEST(GlossyReflectionImage, NestedGlossyTakesOneSampleAndDepthLimitsRecursion) {
  const uint64_t primary = 36;  // 6x6 pixels, 1 sample, all on the floor
  auto reflectionRays = [](const json& scene) {
    return render(scene).stats.rays[static_cast<size_t>(RayKind::Reflection)];
  };
  // Floor: 8 rays, each hitting the ceiling, which (nested) traces 1 ray back
  // to the floor; the floor there is at depth 2 and traces none.
  EXPECT_EQ(reflectionRays(facingPlanes(8, 2)), primary * (8 + 8));
  // A mirror floor does not multi-sample, so the ceiling takes its 8 samples.
  EXPECT_EQ(reflectionRays(facingPlanes(0, 2)), primary * (1 + 8));
  // Depth 1: only the floor's own rays.
  EXPECT_EQ(reflectionRays(facingPlanes(8, 1)), primary * 8);
}

TEST(GlossyReflectionImage, EnvironmentParameterOverridesTheSceneEnvironment) {
  json params = mirrorParams(true);
  params["environment"] = "sky";
  json scene = planeScene(0.f, params);
  scene["shaders"].push_back({{"name", "sky"},
                              {"type", "passforge_environment"},
                              {"params", {{"type", "constant"}, {"color", {1, 2, 3}}}}});
  RenderJobResult r = render(scene);
  expectColorNear(pixelOf(r.image, "glossy_reflection", 1, 1),
                  Color(0.5f * 1.f * 0.3f, 1.f * 2.f * 0.3f, 2.f * 3.f * 0.3f), 1e-5f, "node env");
  // The camera still sees the scene environment elsewhere; a material environment
  // is used when the shader has none.
  json material = planeScene(0.f, mirrorParams(false));
  material["shaders"].push_back({{"name", "sky"},
                                 {"type", "passforge_environment"},
                                 {"params", {{"type", "constant"}, {"color", {1, 1, 1}}}}});
  material["materials"][0]["environment"] = "sky";
  RenderJobResult m = render(material);
  expectColorNear(pixelOf(m.image, "glossy_reflection", 1, 1), Color(0.15f, 0.3f, 0.6f), 1e-5f,
                  "material env");
}

TEST(GlossyReflectionImage, BaseMaterialThatIsNotIlluminationGoesToEmission) {
  json params = mirrorParams(true);
  params["base_material"] = "flat";
  json scene = planeScene(0.f, params);
  scene["shaders"].push_back(
      {{"name", "flat"}, {"type", "test_emit_color"}, {"params", {{"color", {0.3, 0.2, 0.1}}}}});
  RenderJobResult r = render(scene);
  expectColorNear(pixelOf(r.image, "emission", 2, 2), Color(0.3f, 0.2f, 0.1f), 1e-6f, "emission");
  expectColorNear(pixelOf(r.image, "glossy_reflection", 2, 2), Color(0.03f, 0.12f, 0.48f), 1e-5f,
                  "glossy");
  expectBeautyIsSumOfLightingPasses(r.image);
}

TEST(GlossyReflectionImage, BitIdenticalForAnyThreadCountAndTileOrder) {
  json scene = highlightScene(anisoParams(0.3f, 0.1f, {1, 0, 1}));
  scene["options"]["tile_size"] = 8;
  SceneDesc desc = testing::parseTestScene(scene.dump());
  BuiltScene built = buildScene(desc, testing::glossyTestShaders());
  RenderJobResult one =
      renderBuiltScene(desc, built, RenderJobOptions{std::nullopt, 1, false, false});
  RenderJobResult two =
      renderBuiltScene(desc, built, RenderJobOptions{std::nullopt, 2, true, false});
  const std::vector<float>& a = layerNamed(one.image, "glossy_reflection").pixels;
  const std::vector<float>& b = layerNamed(two.image, "glossy_reflection").pixels;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
  EXPECT_GT(*std::max_element(a.begin(), a.end()), 0.05f);
}

}  // namespace
}  // namespace pf
