// Occlusion shaders rendered at analytic configurations: an open plane, a
// point beside an (effectively) infinite wall, finite reach with falloff,
// labels, bent normals, alpha, environment sampling, reflective probes, the
// utility passes and their determinism.
//
// Monte Carlo tolerances: a pixel's value is the mean of n = spp * samples
// probe values in [0, 1], so its standard deviation is at most 0.5 / sqrt(n);
// a mean over P pixels (independently scrambled patterns) at most
// 0.5 / sqrt(n P). Tests allow 4 of those sigmas (the patterns are stratified,
// so the real error is far smaller). The walls are 2000 units wide and high,
// 0.5 from the point: the directions that pass them (slope > 2000) weigh < 1e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "render/render_job.h"
#include "render/scene_builder.h"
#include "scene/scene_parser.h"
#include "shaders/registry.h"
#include "support/test_shaders.h"

namespace pf {
namespace {

using nlohmann::json;

constexpr int kStrip = 256;  // pixels of the 1-pixel-wide strip renders
constexpr int kSpp = 4;

float mcTolerance(int probesPerPixel, int pixels) {
  return 4.f * 0.5f / std::sqrt(static_cast<float>(probesPerPixel) * static_cast<float>(pixels));
}

RenderJobResult render(const json& scene, const ShaderRegistry& registry = builtinShaders(),
                       RenderJobOptions options = RenderJobOptions{std::nullopt, 2, false, false}) {
  SceneDesc d =
      parseSceneText(scene.dump(), "occlusion-test.json", ".", {}, registry, builtinLights());
  BuiltScene built = buildScene(d, registry);
  return renderBuiltScene(d, built, options);
}

const ImageLayer& layer(const RenderJobResult& r, const std::string& name) {
  for (const ImageLayer& l : r.image.layers)
    if (l.name == name) return l;
  throw std::runtime_error("no layer " + name);
}

// Channel c of every pixel of a layer.
std::vector<float> channel(const RenderJobResult& r, const std::string& name, size_t c) {
  const ImageLayer& l = layer(r, name);
  const size_t n = l.channels.size();
  std::vector<float> out;
  for (size_t i = c; i < l.pixels.size(); i += n) out.push_back(l.pixels[i]);
  return out;
}

double mean(const std::vector<float>& v) {
  double s = 0.0;
  for (float x : v) s += x;
  return s / static_cast<double>(v.size());
}

// A floor quad (y = 0, facing +Y) seen from above by an orthographic camera at
// height 0.5 centered on (x0, z0): a strip of 1 x kStrip pixels along z (or
// along x with alongX). The camera sits below any "ceiling" at y > 0.5.
json floorScene(float x0, bool alongX = false, int height = kStrip) {
  return json{
      {"options", {{"width", 1}, {"height", height}, {"samples", kSpp}, {"tile_size", 16}}},
      {"camera",
       {{"projection", "orthographic"},
        {"eye", {x0, 0.5, 0.0}},
        {"target", {x0, 0.0, 0.0}},
        {"up", alongX ? json{1, 0, 0} : json{0, 0, 1}},
        {"ortho_height", 2.0}}},
      {"environment", {{"type", "constant"}, {"color", {1, 1, 1}}}},
      {"shaders", json::array()},
      {"materials", json::array()},
      {"objects", {{{"name", "plane"}, {"type", "quad"}, {"size", {2000, 2000}}}}},
      {"instances", {{{"name", "floor"}, {"object", "plane"}, {"material", "m"}, {"label", 1}}}},
      {"outputs", {{"exr", "unused.exr"}, {"passes", {"beauty", "lighting", "utility", "data"}}}},
  };
}

// A wall at x = `x` facing -X (toward the strip at smaller x).
void addWall(json& scene, float x, int label = 2, const std::string& name = "wall") {
  scene["instances"].push_back({{"name", name},
                                {"object", "plane"},
                                {"material", "m"},
                                {"label", label},
                                {"transform", {{"rotate", {0, 0, 90}}, {"translate", {x, 0, 0}}}}});
}

// The scene's material "m" is the shader node `shader` (plus helper nodes).
void setMaterial(json& scene, json shader, std::vector<json> helpers = {}) {
  shader["name"] = "root";
  scene["shaders"] = json::array({shader});
  for (json& h : helpers) scene["shaders"].push_back(h);
  scene["materials"] = json::array({{{"name", "m"}, {"surface", "root"}}});
}

json ao(json params) {
  return json{{"type", "mib_amb_occlusion"}, {"params", params}};
}

// E[g(d)] over the cosine-weighted hemisphere about +Y, midpoint rule in (theta, phi).
double cosineHemisphereMean(const std::function<double(double dx)>& g) {
  const int nt = 2000, np = 2000;
  double sum = 0.0;
  for (int i = 0; i < nt; ++i) {
    const double th = (i + 0.5) * (M_PI / 2) / nt;
    const double w = std::cos(th) * std::sin(th) / M_PI * (M_PI / 2 / nt) * (2 * M_PI / np);
    for (int j = 0; j < np; ++j) {
      const double ph = (j + 0.5) * 2 * M_PI / np;
      sum += w * g(std::sin(th) * std::cos(ph));
    }
  }
  return sum;
}

// --- the analytic cases --------------------------------------------------------------

TEST(OcclusionImage, OpenPlaneGivesExactlyBright) {
  json s = floorScene(0.f);
  setMaterial(s, ao({{"samples", 16}, {"bright", {0.3, 0.6, 0.9}}, {"dark", {0.1, 0.1, 0.1}}}));
  RenderJobResult r = render(s);
  for (size_t c = 0; c < 3; ++c) {
    const float want = c == 0 ? 0.3f : c == 1 ? 0.6f : 0.9f;
    for (float v : channel(r, "emission", c)) ASSERT_NEAR(v, want, 1e-6f);
    for (float v : channel(r, "occlusion", c)) ASSERT_NEAR(v, want, 1e-6f);
  }
  for (float a : channel(r, "occlusion", 3)) ASSERT_NEAR(a, 1.f, 1e-6f);
  EXPECT_GT(r.stats.rays[static_cast<size_t>(RayKind::Occlusion)], 0u);
}

TEST(OcclusionImage, BesideAnInfiniteWallHalfTheCosineHemisphereIsOpen) {
  const int samples = 64;
  json s = floorScene(0.5f);
  addWall(s, 1.f);
  setMaterial(s, ao({{"samples", samples}, {"spread", 1.0}}));
  RenderJobResult r = render(s);
  const std::vector<float> occ = channel(r, "emission", 0);
  for (float v : occ) ASSERT_NEAR(v, 0.5f, mcTolerance(samples * kSpp, 1));
  EXPECT_NEAR(mean(occ), 0.5, mcTolerance(samples * kSpp, kStrip));
  // The occlusion pass holds the same, with the occlusion in alpha.
  EXPECT_NEAR(mean(channel(r, "occlusion", 3)), 0.5, mcTolerance(samples * kSpp, kStrip));
}

TEST(OcclusionImage, FiniteMaxDistanceWithFalloffMatchesTheIntegral) {
  const int samples = 64;
  const double a = 0.5, D = 2.0;  // distance to the wall, max_distance
  double expected[3];
  for (int p = 1; p <= 2; ++p) {
    expected[p] = cosineHemisphereMean([&](double dx) {
      if (dx <= 0.0) return 1.0;
      const double t = a / dx;  // distance to the wall along d
      return t >= D ? 1.0 : std::pow(t / D, p);
    });
    json s = floorScene(0.5f);
    addWall(s, 1.f);
    setMaterial(s,
                ao({{"samples", samples}, {"spread", 1.0}, {"max_distance", D}, {"falloff", p}}));
    RenderJobResult r = render(s);
    EXPECT_NEAR(mean(channel(r, "emission", 0)), expected[p], mcTolerance(samples * kSpp, kStrip))
        << "falloff " << p;
  }
  // The two falloffs differ far beyond the tolerance, so both checks mean something.
  EXPECT_GT(expected[1] - expected[2], 0.03);
  EXPECT_GT(1.0 - expected[1], 0.1);
}

TEST(OcclusionImage, MaxDistanceBoundsTheProbeRays) {
  // The wall is 0.5 away: with max_distance 0.4 no probe can reach it.
  json s = floorScene(0.5f);
  addWall(s, 1.f);
  setMaterial(s, ao({{"samples", 32}, {"spread", 1.0}, {"max_distance", 0.4}}));
  RenderJobResult r = render(s);
  for (float v : channel(r, "emission", 0)) ASSERT_EQ(v, 1.f);
}

TEST(OcclusionImage, SpreadZeroProbesOneDirection) {
  // A 0.5-wide strip of ceiling at y = 1 over x in [-0.25, 0.25].
  auto sceneWith = [](double spread) {
    json s = floorScene(0.f, /*alongX=*/true, 64);
    s["objects"].push_back({{"name", "patch"}, {"type", "quad"}, {"size", {0.5, 2000}}});
    s["instances"].push_back({{"name", "ceiling"},
                              {"object", "patch"},
                              {"material", "m"},
                              {"transform", {{"translate", {0, 1, 0}}}}});
    setMaterial(s, ao({{"samples", 16}, {"spread", spread}}));
    return s;
  };
  RenderJobResult r = render(sceneWith(0.0));
  const std::vector<float> occ = channel(r, "emission", 0), x = channel(r, "P", 0);
  const float halfPixel = 1.f / 64.f;
  int under = 0, beside = 0;
  for (size_t i = 0; i < occ.size(); ++i) {
    if (std::abs(x[i]) < 0.25f - halfPixel) {
      EXPECT_EQ(occ[i], 0.f) << "x " << x[i];  // every probe goes straight up into the patch
      ++under;
    } else if (std::abs(x[i]) > 0.25f + halfPixel) {
      EXPECT_EQ(occ[i], 1.f) << "x " << x[i];
      ++beside;
    }
  }
  EXPECT_GT(under, 10);
  EXPECT_GT(beside, 10);
  // A wide cone under the same patch sees around it.
  RenderJobResult wide = render(sceneWith(1.0));
  const std::vector<float> wideOcc = channel(wide, "emission", 0);
  const std::vector<float> wideX = channel(wide, "P", 0);
  for (size_t i = 0; i < wideOcc.size(); ++i)
    if (std::abs(wideX[i]) < 0.05f) {
      EXPECT_GT(wideOcc[i], 0.5f);
      EXPECT_LT(wideOcc[i], 0.95f);
    }
}

TEST(OcclusionImage, ReflectiveProbesAroundTheMirrorDirection) {
  // Viewed at 45 degrees from -X: the mirror direction climbs toward +X.
  auto sceneWith = [](float wallX, bool reflective) {
    json s = floorScene(0.f, false, 64);
    s["options"]["width"] = 64;
    s["camera"] = {{"projection", "orthographic"},
                   {"eye", {-0.5, 0.5, 0}},
                   {"target", {0, 0, 0}},
                   {"up", {0, 1, 0}},
                   {"ortho_height", 0.5}};
    json wall = {
        {"name", "wall"},
        {"object", "plane"},
        {"material", "m"},
        {"transform", {{"rotate", {0, 0, wallX > 0 ? 90 : -90}}, {"translate", {wallX, 0, 0}}}}};
    s["instances"].push_back(wall);
    setMaterial(s, ao({{"samples", 8}, {"spread", 0.0}, {"reflective", reflective}}));
    return s;
  };
  auto floorValues = [](const RenderJobResult& r, const std::string& pass) {
    std::vector<float> v = channel(r, pass, 0), y = channel(r, "P", 1), out;
    for (size_t i = 0; i < v.size(); ++i)
      if (std::abs(y[i]) < 1e-4f) out.push_back(v[i]);
    return out;
  };
  RenderJobResult ahead = render(sceneWith(1.f, true));
  std::vector<float> v = floorValues(ahead, "reflection_occlusion");
  ASSERT_GT(v.size(), 1000u);
  for (float x : v) ASSERT_EQ(x, 0.f);  // every mirror probe hits the wall ahead
  for (float x : floorValues(ahead, "occlusion")) ASSERT_EQ(x, 0.f);  // not written
  for (float x : floorValues(render(sceneWith(-1.f, true)), "reflection_occlusion"))
    ASSERT_EQ(x, 1.f);  // the wall behind is not in the mirror direction
  for (float x : floorValues(render(sceneWith(1.f, false)), "occlusion"))
    ASSERT_EQ(x, 1.f);  // straight up: open
}

TEST(OcclusionImage, LabelsIncludeExcludeAndNonSelf) {
  const int samples = 64;
  const float tol = mcTolerance(samples * kSpp, kStrip);
  auto occlusion = [&](json params, int wallLabel, bool standIn = false) {
    json s = floorScene(0.5f);
    if (standIn) {
      addWall(s, 0.75f, 2, "stand_in");
      addWall(s, 1.f, 3);
    } else {
      addWall(s, 1.f, wallLabel);
    }
    params["samples"] = samples;
    params["spread"] = 1.0;
    setMaterial(s, ao(params));
    return mean(channel(render(s), "emission", 0));
  };
  EXPECT_NEAR(occlusion(json::object(), 2), 0.5, tol);
  EXPECT_NEAR(occlusion({{"id_inclexcl", 2}}, 2), 0.5, tol);
  EXPECT_EQ(occlusion({{"id_inclexcl", 3}}, 2), 1.0);   // only label 3 occludes: none here
  EXPECT_EQ(occlusion({{"id_inclexcl", -2}}, 2), 1.0);  // label 2 excluded
  EXPECT_NEAR(occlusion({{"id_inclexcl", -3}}, 2), 0.5, tol);
  // Floor and wall both label 1: no self-occlusion among them.
  EXPECT_EQ(occlusion({{"id_nonself", 1}}, 1), 1.0);
  EXPECT_NEAR(occlusion({{"id_nonself", 1}}, 2), 0.5, tol);
  // An excluded stand-in wall in front: the probes continue to the wall behind it.
  EXPECT_NEAR(occlusion({{"id_inclexcl", -2}}, 0, true), 0.5, tol);
  EXPECT_NEAR(occlusion(json::object(), 0, true), 0.5, tol);
}

TEST(OcclusionImage, BentNormalBesideTheWallPointsAwayFromIt) {
  const int samples = 256;
  json s = floorScene(0.5f);
  addWall(s, 1.f);
  setMaterial(s, ao({{"samples", samples}, {"spread", 1.0}}));  // mode 0: the pass regardless
  RenderJobResult r = render(s);
  // Unoccluded directions are those with dx < 0: their cosine-weighted mean
  // per sample is (-2 / (3 pi), 1/3, 0); b = normalize(N + sum).
  const Vec3 expected = normalize(
      Vec3(0.f, 1.f, 0.f) + static_cast<float>(samples) * Vec3(-2.f / (3.f * kPi), 1.f / 3.f, 0.f));
  const Vec3 got = normalize(Vec3(static_cast<float>(mean(channel(r, "bent_normal", 0))),
                                  static_cast<float>(mean(channel(r, "bent_normal", 1))),
                                  static_cast<float>(mean(channel(r, "bent_normal", 2)))) *
                                 2.f -
                             Vec3(1.f));
  // Per camera sample the direction's noise is ~0.06 rad; over 1024 samples
  // 4 sigma is 0.008 rad, plus the O(sigma^2) bias of averaging unit vectors.
  EXPECT_LT(std::acos(std::min(1.f, dot(got, expected))), 0.015f)
      << got.x << " " << got.y << " " << got.z;
  EXPECT_NEAR(mean(channel(r, "bent_normal", 3)), 0.5, mcTolerance(samples * kSpp, kStrip));

  // Output mode 2 returns the same encoding as the pass.
  setMaterial(s, ao({{"samples", samples}, {"spread", 1.0}, {"output_mode", 2}}));
  RenderJobResult m2 = render(s);
  for (size_t c = 0; c < 3; ++c)
    EXPECT_NEAR(mean(channel(m2, "emission", c)), mean(channel(r, "bent_normal", c)), 1e-6);
}

TEST(OcclusionImage, OcclusionInAlphaReachesBentNormalEnv) {
  const int samples = 64;
  auto value = [&](bool inAlpha) {
    json s = floorScene(0.5f);
    addWall(s, 1.f);
    setMaterial(s,
                {{"type", "mib_bent_normal_env"},
                 {"params", {{"bent_normals", {{"connect", "bent"}}}, {"strength", 1.0}}}},
                {{{"name", "bent"},
                  {"type", "mib_amb_occlusion"},
                  {"params",
                   {{"samples", samples},
                    {"spread", 1.0},
                    {"output_mode", 2},
                    {"occlusion_in_alpha", inAlpha}}}}});
    return channel(render(s), "emission", 0);
  };
  // Constant environment 1: the result is strength x alpha.
  EXPECT_NEAR(mean(value(true)), 0.5, mcTolerance(samples * kSpp, kStrip));
  for (float v : value(false)) ASSERT_NEAR(v, 1.f, 1e-6f);
}

TEST(OcclusionImage, BentNormalEnvLooksUpItsOwnThenTheMaterialsThenTheScenesEnvironment) {
  auto emission = [](bool ownEnvironment, bool materialEnvironment) {
    json s = floorScene(0.f);
    json params = {{"strength", 1.0}, {"occlusion_in_alpha", false}};
    if (ownEnvironment) params["environment"] = "own";
    setMaterial(s, {{"type", "mib_bent_normal_env"}, {"params", params}},
                {{{"name", "own"},
                  {"type", "passforge_environment"},
                  {"params", {{"type", "constant"}, {"color", {0.9, 0.1, 0.2}}}}},
                 {{"name", "mat"},
                  {"type", "passforge_environment"},
                  {"params", {{"type", "constant"}, {"color", {0.3, 0.5, 0.7}}}}}});
    if (materialEnvironment) s["materials"][0]["environment"] = "mat";
    RenderJobResult r = render(s);
    return Color(static_cast<float>(mean(channel(r, "emission", 0))),
                 static_cast<float>(mean(channel(r, "emission", 1))),
                 static_cast<float>(mean(channel(r, "emission", 2))), 1.f);
  };
  auto expectRgb = [](const Color& c, float r, float g, float b) {
    EXPECT_NEAR(c.r, r, 1e-6f);
    EXPECT_NEAR(c.g, g, 1e-6f);
    EXPECT_NEAR(c.b, b, 1e-6f);
  };
  expectRgb(emission(true, true), 0.9f, 0.1f, 0.2f);
  expectRgb(emission(false, true), 0.3f, 0.5f, 0.7f);
  expectRgb(emission(false, false), 1.f, 1.f, 1.f);  // the scene's constant environment
}

TEST(OcclusionImage, EnvironmentModeWithAConstantEnvironment) {
  const int samples = 64;
  const json params = {{"samples", samples},
                       {"spread", 1.0},
                       {"output_mode", 1},
                       {"bright", {0.5, 1.0, 1.0}},
                       {"dark", {0.1, 0.0, 0.0}}};
  json open = floorScene(0.f);
  open["environment"]["color"] = {0.4, 0.6, 0.8};
  setMaterial(open, ao(params));
  RenderJobResult r = render(open);
  for (float v : channel(r, "emission", 0)) ASSERT_NEAR(v, 0.1f + 0.5f * 0.4f, 1e-6f);
  for (float v : channel(r, "emission", 2)) ASSERT_NEAR(v, 0.8f, 1e-6f);

  json wall = open;
  wall["camera"]["eye"][0] = 0.5;
  wall["camera"]["target"][0] = 0.5;
  addWall(wall, 1.f);
  RenderJobResult w = render(wall);
  // dark + bright * env * (unoccluded fraction 0.5).
  const float tol = mcTolerance(samples * kSpp, kStrip);
  EXPECT_NEAR(mean(channel(w, "emission", 0)), 0.1 + 0.5 * 0.4 * 0.5, tol);
  EXPECT_NEAR(mean(channel(w, "emission", 1)), 0.6 * 0.5, tol);
}

// --- wiring ----------------------------------------------------------------------------

TEST(OcclusionImage, AsAmbientTextureOfPhongAndAsUserLight) {
  const int samples = 64;
  const float tol = mcTolerance(samples * kSpp, kStrip);
  json s = floorScene(0.5f);
  addWall(s, 1.f);
  s["shaders"] = {{{"name", "ao"},
                   {"type", "mib_amb_occlusion"},
                   {"params", {{"samples", samples}, {"spread", 1.0}}}},
                  {{"name", "root"},
                   {"type", "mib_illum_phong"},
                   {"params", {{"ambient", {{"connect", "ao"}}}, {"ambience", {0.5, 0.5, 0.5}}}}}};
  s["materials"] = {{{"name", "m"}, {"surface", "root"}}};
  RenderJobResult r = render(s);
  EXPECT_NEAR(mean(channel(r, "ambient", 0)), 0.25, 0.5 * tol);  // 0.5 x occlusion
  EXPECT_NEAR(mean(channel(r, "occlusion", 0)), 0.5, tol);
  for (float v : channel(r, "emission", 0)) ASSERT_EQ(v, 0.f);

  // As a user light: color x occlusion arriving along N (dot_nl = 1).
  json l = floorScene(0.5f);
  addWall(l, 1.f);
  l["lights"] = {
      {{"name", "sky"}, {"type", "user"}, {"shader", "ao"}, {"color", {1.0, 0.5, 0.25}}}};
  l["shaders"] = {{{"name", "ao"},
                   {"type", "mib_amb_occlusion"},
                   {"params", {{"samples", samples}, {"spread", 1.0}}}},
                  {{"name", "root"},
                   {"type", "mib_illum_lambert"},
                   {"params", {{"diffuse", {0.8, 0.8, 0.8}}, {"mode", 4}}}}};
  l["materials"] = {{{"name", "m"}, {"surface", "root"}}};
  RenderJobResult lit = render(l);
  EXPECT_NEAR(mean(channel(lit, "diffuse", 0)), 0.8 * 0.5, 0.8 * tol);
  EXPECT_NEAR(mean(channel(lit, "diffuse", 2)), 0.8 * 0.25 * 0.5, 0.8 * 0.25 * tol);
  // The light's occlusion shader still writes the occlusion pass of the camera hit.
  EXPECT_NEAR(mean(channel(lit, "occlusion", 0)), 0.5, tol);
}

TEST(OcclusionImage, UtilityPassesStayOutOfBeauty) {
  // The occlusion feeds `ambience` of a phong whose `ambient` is 0: it is
  // computed (the pass is written) but no lighting term uses it.
  json s = floorScene(0.5f);
  addWall(s, 1.f);
  s["lights"] = {{{"name", "sun"}, {"type", "directional"}, {"direction", {0.3, -1, 0.2}}}};
  s["shaders"] = {
      {{"name", "ao"}, {"type", "mib_amb_occlusion"}, {"params", {{"samples", 16}}}},
      {{"name", "root"},
       {"type", "mib_illum_phong"},
       {"params", {{"ambience", {{"connect", "ao"}}}, {"diffuse", {0.7, 0.7, 0.7}}, {"mode", 4}}}}};
  s["materials"] = {{{"name", "m"}, {"surface", "root"}}};
  RenderJobResult with = render(s);
  s["shaders"][1]["params"].erase("ambience");
  RenderJobResult without = render(s);
  EXPECT_GT(mean(channel(with, "occlusion", 3)), 0.3);
  EXPECT_EQ(mean(channel(without, "occlusion", 3)), 0.0);
  const std::vector<float> a = layer(with, "beauty").pixels, b = layer(without, "beauty").pixels;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
}

TEST(OcclusionImage, BitIdenticalAcrossThreadsTileOrderAndRegions) {
  SceneDesc d = testing::cornellTestScene(40, 30, 2);
  d.options.finalGather.enabled = true;
  d.options.finalGather.rays = 8;
  ShaderDesc occ{"ao", "mib_amb_occlusion", {}, {}};
  occ.params["samples"].value = ParamValue::ofInteger(8);
  occ.params["max_distance"].value = ParamValue::ofScalar(0.8f);
  occ.params["id_inclexcl"].value = ParamValue::ofInteger(-7);  // the ball does not occlude
  ShaderDesc refl{"rao", "mib_amb_occlusion", {}, {}};
  refl.params["reflective"].value = ParamValue::ofBoolean(true);
  refl.params["samples"].value = ParamValue::ofInteger(4);
  ShaderDesc phong{"phong", "mib_illum_phong", {}, {}};
  phong.params["ambient"].connection = "ao";
  phong.params["ambience"].value = ParamValue::ofColor(0.3f, 0.3f, 0.3f);
  phong.params["specular"].connection = "rao";
  phong.params["diffuse"].value = ParamValue::ofColor(0.5f, 0.5f, 0.5f);
  d.shaders.insert(d.shaders.end(), {occ, refl, phong});
  d.materials[0].surface = "phong";
  d.materials[1].surface = "phong";  // the ball too (label 7: it does not occlude)
  d.outputs.passes = {"beauty", "lighting", "utility", "data"};
  const ShaderRegistry& reg = testing::testShaders();
  auto run = [&](RenderJobOptions o) {
    BuiltScene built = buildScene(d, reg);
    return renderBuiltScene(d, built, o);
  };
  RenderJobResult one = run({std::nullopt, 1, false, false});
  RenderJobResult two = run({std::nullopt, 2, true, false});
  Region region{7, 5, 29, 23};
  RenderJobResult part = run({region, 2, false, false});
  ASSERT_EQ(one.image.layers.size(), two.image.layers.size());
  for (size_t li = 0; li < one.image.layers.size(); ++li) {
    const ImageLayer& a = one.image.layers[li];
    const ImageLayer& b = two.image.layers[li];
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0)
        << a.name;
    const size_t nc = a.channels.size();
    for (int y = region.y0; y < region.y1; ++y)
      for (int x = region.x0; x < region.x1; ++x)
        for (size_t c = 0; c < nc; ++c) {
          const float u = a.pixels[(static_cast<size_t>(y) * 40 + static_cast<size_t>(x)) * nc + c];
          const float v = part.image.layers[li].pixels[(static_cast<size_t>(y - region.y0) *
                                                            static_cast<size_t>(region.width()) +
                                                        static_cast<size_t>(x - region.x0)) *
                                                           nc +
                                                       c];
          ASSERT_EQ(std::memcmp(&u, &v, sizeof(float)), 0) << a.name << " " << x << "," << y;
        }
  }
  // Not trivially empty: the utility passes and indirect light were written.
  EXPECT_GT(mean(channel(one, "occlusion", 3)), 0.2);
  EXPECT_GT(mean(channel(one, "reflection_occlusion", 3)), 0.05);
  EXPECT_GT(mean(channel(one, "indirect", 0)), 0.0);
}

}  // namespace
}  // namespace pf
