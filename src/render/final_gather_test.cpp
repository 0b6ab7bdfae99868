// Final gathering: irradiance and occlusion at analytic configurations, one
// gather per camera sample shared by the shaders that ask, one bounce only,
// max_distance, and mib_fg_occlusion's fallback when gathering is off.
//
// Tolerances: a pixel's gathered value is the mean of n = spp * rays values,
// each in [0, 1] (the occlusion) or [0, max] (irradiance), so over P pixels its
// standard deviation is at most range / 2 / sqrt(n P); tests allow 4 of those.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "render/render_job.h"
#include "render/scene_builder.h"
#include "scene/scene_parser.h"
#include "shaders/registry.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

using nlohmann::json;

constexpr int kPixels = 256, kSpp = 4, kRays = 64;

// Emits its color (not decomposed: lands in emission when it is the material).
class GlowShader : public Shader {
 public:
  explicit GlowShader(const ShaderInputs& in) : color_(in.get("color")) {}
  Color eval(ShadingContext& ctx) const override { return color_.color(ctx); }

 private:
  Input color_;
};
const ShaderType kGlow{"test_glow",
                       "test",
                       {colorParam("color", Color(1, 1, 1, 1), "")},
                       [](const ShaderInputs& in, const ShaderBuildContext&) {
                         return std::unique_ptr<Shader>(new GlowShader(in));
                       }};

const ShaderRegistry& registry() {
  static const ShaderRegistry r([] {
    std::vector<const ShaderType*> types = builtinShaders().types();
    types.push_back(&kGlow);
    return types;
  }());
  return r;
}

float tolerance(float range, int pixels = kPixels) {
  return 4.f * range * 0.5f / std::sqrt(static_cast<float>(kSpp * kRays * pixels));
}

RenderJobResult render(const json& scene) {
  const ShaderRegistry& reg = registry();
  SceneDesc d = parseSceneText(scene.dump(), "fg-test.json", ".", {}, reg, builtinLights());
  BuiltScene built = buildScene(d, reg);
  return renderBuiltScene(d, built, RenderJobOptions{std::nullopt, 2, false, false});
}

std::vector<float> channel(const RenderJobResult& r, const std::string& name, size_t c) {
  for (const ImageLayer& l : r.image.layers)
    if (l.name == name) {
      std::vector<float> out;
      for (size_t i = c; i < l.pixels.size(); i += l.channels.size()) out.push_back(l.pixels[i]);
      return out;
    }
  throw std::runtime_error("no layer " + name);
}

double mean(const std::vector<float>& v) {
  double s = 0.0;
  for (float x : v) s += x;
  return s / static_cast<double>(v.size());
}

uint64_t rays(const RenderJobResult& r, RayKind k) {
  return r.stats.rays[static_cast<size_t>(k)];
}

// A lambert floor (diffuse kd, its ambient from mib_fg_occlusion) under a
// constant environment, seen from above as a 1 x kPixels strip at x = 0.5;
// optionally a wall at x = 1 whose material emits (1, 0.6, 0) (test_glow).
json scene(bool finalGather, bool wall, float maxDistance = 0.f) {
  json s = {
      {"options",
       {{"width", 1},
        {"height", kPixels},
        {"samples", kSpp},
        {"final_gather",
         {{"enabled", finalGather}, {"rays", kRays}, {"max_distance", maxDistance}}}}},
      {"camera",
       {{"projection", "orthographic"},
        {"eye", {0.5, 0.5, 0}},
        {"target", {0.5, 0, 0}},
        {"up", {0, 0, 1}},
        {"ortho_height", 2}}},
      {"environment", {{"type", "constant"}, {"color", {0.2, 0.4, 0.8}}}},
      {"shaders",
       {{{"name", "fallback"},
         {"type", "mib_amb_occlusion"},
         {"params", {{"samples", 64}, {"spread", 1.0}}}},
        {{"name", "fgocc"},
         {"type", "mib_fg_occlusion"},
         {"params", {{"result_when_fg_is_off", {{"connect", "fallback"}}}}}},
        {{"name", "floor_shader"},
         {"type", "mib_illum_lambert"},
         {"params",
          {{"ambience", {1, 1, 1}},
           {"ambient", {{"connect", "fgocc"}}},
           {"diffuse", {0.5, 0.5, 0.5}}}}},
        {{"name", "glow"}, {"type", "test_glow"}, {"params", {{"color", {1.0, 0.6, 0.0}}}}}}},
      {"materials",
       {{{"name", "floor"}, {"surface", "floor_shader"}}, {{"name", "wall"}, {"surface", "glow"}}}},
      {"objects", {{{"name", "plane"}, {"type", "quad"}, {"size", {2000, 2000}}}}},
      {"instances", {{{"name", "floor"}, {"object", "plane"}, {"material", "floor"}}}},
      {"outputs", {{"exr", "unused.exr"}, {"passes", {"beauty", "lighting", "utility"}}}},
  };
  if (wall)
    s["instances"].push_back({{"name", "wall"},
                              {"object", "plane"},
                              {"material", "wall"},
                              {"transform", {{"rotate", {0, 0, 90}}, {"translate", {1, 0, 0}}}}});
  return s;
}

TEST(FinalGather, OpenPlaneGathersTheEnvironmentExactlyOncePerCameraSample) {
  RenderJobResult r = render(scene(true, false));
  // Every gather ray leaves: irradiance = the environment, occlusion = 1.
  for (float v : channel(r, "indirect", 0)) ASSERT_NEAR(v, 0.5f * 0.2f, 1e-6f);
  for (float v : channel(r, "indirect", 2)) ASSERT_NEAR(v, 0.5f * 0.8f, 1e-6f);
  for (float v : channel(r, "ambient", 0)) ASSERT_NEAR(v, 1.f, 1e-6f);  // mib_fg_occlusion
  for (float v : channel(r, "occlusion", 0)) ASSERT_NEAR(v, 1.f, 1e-6f);
  // The lambert and mib_fg_occlusion share one gather per camera sample, and
  // the gather rays' hits do not gather again (no wall here: none hit anyway).
  EXPECT_EQ(rays(r, RayKind::FinalGather), rays(r, RayKind::Camera) * kRays);
  EXPECT_EQ(rays(r, RayKind::Occlusion), 0u);  // the fallback is never evaluated
}

TEST(FinalGather, BesideAWallHalfTheGatherSeesIt) {
  RenderJobResult r = render(scene(true, true));
  // Cosine-weighted: half the gather rays hit the emitting wall.
  EXPECT_NEAR(mean(channel(r, "ambient", 0)), 0.5, tolerance(1.f));
  EXPECT_NEAR(mean(channel(r, "indirect", 0)), 0.5 * (0.5 * 0.2 + 0.5 * 1.0), 0.5 * tolerance(1.f));
  EXPECT_NEAR(mean(channel(r, "indirect", 1)), 0.5 * (0.5 * 0.4 + 0.5 * 0.6), 0.5 * tolerance(1.f));
  EXPECT_NEAR(mean(channel(r, "indirect", 2)), 0.5 * (0.5 * 0.8 + 0.5 * 0.0), 0.5 * tolerance(1.f));
  // The wall's test_glow does not gather: still one gather per camera sample.
  EXPECT_EQ(rays(r, RayKind::FinalGather), rays(r, RayKind::Camera) * kRays);
  // Beauty holds the indirect light.
  const std::vector<float> beauty = channel(r, "beauty", 0), indirect = channel(r, "indirect", 0),
                           ambient = channel(r, "ambient", 0);
  for (size_t i = 0; i < beauty.size(); ++i) ASSERT_FLOAT_EQ(beauty[i], ambient[i] + indirect[i]);
}

TEST(FinalGather, GatherHitsAreShadedWithoutGatheringAgain) {
  // The wall is a lambert that would gather if its hits were gather points.
  json s = scene(true, true);
  s["materials"][1]["surface"] = "floor_shader";
  RenderJobResult r = render(s);
  EXPECT_EQ(rays(r, RayKind::FinalGather), rays(r, RayKind::Camera) * kRays);
  // The wall's lambert sees ambient from mib_fg_occlusion = 1 (not gathered
  // there), so each hit returns 1 x 1: indirect = 0.5 x (0.5 env + 0.5 x 1).
  EXPECT_NEAR(mean(channel(r, "indirect", 0)), 0.5 * (0.5 * 0.2 + 0.5 * 1.0), 0.5 * tolerance(1.f));
}

TEST(FinalGather, MaxDistanceBoundsTheGatherRays) {
  // The wall is at least 0.5 away along any ray: with 0.25 no gather ray reaches it.
  RenderJobResult r = render(scene(true, true, 0.25f));
  for (float v : channel(r, "ambient", 0)) ASSERT_EQ(v, 1.f);
  for (float v : channel(r, "indirect", 0)) ASSERT_NEAR(v, 0.5f * 0.2f, 1e-6f);
}

TEST(FinalGather, OffMeansNoGatherAndTheFallbackResult) {
  RenderJobResult r = render(scene(false, true));
  EXPECT_EQ(rays(r, RayKind::FinalGather), 0u);
  for (float v : channel(r, "indirect", 0)) ASSERT_EQ(v, 0.f);
  // mib_fg_occlusion returns its mib_amb_occlusion: 0.5 beside the wall.
  EXPECT_NEAR(mean(channel(r, "ambient", 0)), 0.5, tolerance(1.f));
  EXPECT_GT(rays(r, RayKind::Occlusion), 0u);
}

}  // namespace
}  // namespace pf
