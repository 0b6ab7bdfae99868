// Shots: motion vectors against analytic flow, motion blur against analytic coverage,
// determinism with blur on, and later frames built by update equal to fresh builds.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "render/render_job.h"
#include "render/scene_builder.h"
#include "scene/frame_motion.h"
#include "scene/scene_file.h"
#include "shaders/registry.h"

namespace pf {
namespace {

SceneFile shotOf(const std::string& text) {
  return SceneFile(text, "shot.json", ".", {}, builtinShaders(), builtinLights());
}

RenderImage renderFrame(const SceneFile& shot, double frame, RenderJobOptions options = {}) {
  SceneDesc desc = shot.at(frame);
  ShotBuilder builder(builtinShaders());
  BuiltScene built = builder.build(desc, frameMotion(shot, desc, true));
  return renderBuiltScene(desc, built, options).image;
}

const ImageLayer& layer(const RenderImage& img, const std::string& name) {
  for (const ImageLayer& l : img.layers)
    if (l.name == name) return l;
  throw std::runtime_error("no layer " + name);
}

float value(const RenderImage& img, const std::string& name, int x, int y, int c = 0) {
  const ImageLayer& l = layer(img, name);
  const int w = img.dataWindow.width();
  return l.pixels[(static_cast<size_t>(y) * w + x) * l.channels.size() + c];
}

bool bitIdentical(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Looking straight down -Y: screen right is +X, screen up is -Z; 32 px over 4 units.
const char* const kTopView = R"("camera": {"projection": "orthographic", "ortho_height": 4,
                                  "eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 0, -1]})";

TEST(MotionVectors, ATranslatingQuadMovesByItsPixelsPerFrame) {
  // 0.5 units right and 0.25 units toward -Z (screen up) per frame: (4, 2) pixels.
  SceneFile shot = shotOf(std::string(R"({"options": {"width": 32, "height": 32, "samples": 1},
    )") + kTopView + R"(,
    "objects": [{"name": "card", "type": "quad", "size": [2, 2]}],
    "instances": [{"name": "card", "object": "card", "transform": {"translate":
      {"keys": [[1, [0, 0, 0]], [3, [1, 0, -0.5]]]}}}],
    "outputs": {"passes": ["instance_id", "motion", "motion_back"]}})");
  RenderImage img = renderFrame(shot, 2);
  int onCard = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const bool hit = value(img, "instance_id", x, y) == 1.f;
      onCard += hit;
      EXPECT_NEAR(value(img, "motion", x, y, 0), hit ? 4.f : 0.f, 1e-4f) << x << "," << y;
      EXPECT_NEAR(value(img, "motion", x, y, 1), hit ? 2.f : 0.f, 1e-4f) << x << "," << y;
      EXPECT_NEAR(value(img, "motion_back", x, y, 0), hit ? -4.f : 0.f, 1e-4f);
      EXPECT_NEAR(value(img, "motion_back", x, y, 1), hit ? -2.f : 0.f, 1e-4f);
      // The third channel, there for Blender's reader, is always 0.
      EXPECT_EQ(value(img, "motion", x, y, 2), 0.f);
      EXPECT_EQ(value(img, "motion_back", x, y, 2), 0.f);
    }
  EXPECT_EQ(onCard, 16 * 16);  // the 2 x 2 card covers 16 x 16 pixels
  // After the last key it holds still: no motion forward.
  RenderImage last = renderFrame(shot, 3);
  EXPECT_NEAR(value(last, "motion", 20, 12, 0), 0.f, 1e-6f);
  EXPECT_NEAR(value(last, "motion_back", 20, 12, 0), -4.f, 1e-4f);
}

TEST(MotionVectors, APanningCameraGivesTheRotationalFlow) {
  // The camera turns 2 degrees to the right per frame inside a sphere: every pixel flows
  // by the analytic image motion of a pure rotation, whatever the depth.
  const float delta = 2.f * kPi / 180.f;
  const int w = 40, h = 30;
  SceneFile shot = shotOf(fmt::format(R"({{"options": {{"width": {}, "height": {}, "samples": 1}},
    "camera": {{"eye": [0, 0, 0], "fov": 40,
               "target": {{"keys": [[1, [0, 0, -1]], [2, [{}, 0, {}]]]}}}},
    "objects": [{{"name": "dome", "type": "sphere", "radius": 10}}],
    "instances": [{{"name": "dome", "object": "dome"}}],
    "outputs": {{"passes": ["motion"]}}}})",
                                      w, h, std::sin(delta), -std::cos(delta)));
  RenderImage img = renderFrame(shot, 1);
  const float hh = std::tan(20.f * kPi / 180.f), aspect = float(w) / float(h);
  const float s = std::sin(delta), c = std::cos(delta);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float sx = (2.f * (x + 0.5f) / w - 1.f) * hh * aspect;
      const float sy = (1.f - 2.f * (y + 0.5f) / h) * hh;
      // The same direction in the turned camera's frame.
      const float sx2 = (c * sx - s) / (s * sx + c), sy2 = sy / (s * sx + c);
      const float flowX = (sx2 - sx) / (hh * aspect) * 0.5f * w;
      const float flowY = (sy2 - sy) / hh * 0.5f * h;
      EXPECT_NEAR(value(img, "motion", x, y, 0), flowX, 2e-3f) << x << "," << y;
      EXPECT_NEAR(value(img, "motion", x, y, 1), flowY, 2e-3f) << x << "," << y;
    }
  EXPECT_LT(value(img, "motion", w / 2, h / 2, 0), -0.8f);  // the scene slides left
}

// A white card (ambient 1, no lights) whose right edge sweeps 1 unit = 8 pixels to the
// right during a half-frame shutter centred on frame 1.
std::string sweepingCard(int samples, const std::string& extra = "") {
  return fmt::format(R"({{"options": {{"width": 64, "height": 8, "samples": {},
      "motion_blur": {{"enabled": true, "shutter_open": -0.25, "shutter_close": 0.25}}}},
    "camera": {{"projection": "orthographic", "ortho_height": 1,
               "eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 0, -1]}},
    "shaders": [{{"name": "white", "type": "mib_illum_lambert",
                 "params": {{"ambience": [1, 1, 1], "ambient": [1, 1, 1], "diffuse": [0, 0, 0]}}}}],
    "materials": [{{"name": "white", "surface": "white"}}],
    "objects": [{{"name": "card", "type": "quad", "size": [4, 4]}}],
    "instances": [{{"name": "card", "object": "card", "material": "white", "transform":
      {{"translate": {{"keys": [[0, [-2, 0, 0]], [2, [2, 0, 0]]]}}}}}}]{}}})",
                     samples, extra);
}

TEST(MotionBlur, AMovingEdgeCoversItsPathByTheShutterFraction) {
  SceneFile shot = shotOf(sweepingCard(64));
  RenderImage img = renderFrame(shot, 1);
  // World x of raster x: 64 px over 8 units. A point u is covered while the right edge
  // 2 + 2t (t in [-0.25, 0.25]) is beyond it: for clamp(2.5 - u, 0, 1) of the shutter,
  // and the left edge -2 + 2t likewise: clamp(u + 2.5, 0, 1). Averaged over the pixel.
  auto coverage = [](float u) {
    return std::min(std::clamp(2.5f - u, 0.f, 1.f), std::clamp(u + 2.5f, 0.f, 1.f));
  };
  float worst = 0.f;
  for (int x = 0; x < 64; ++x) {
    float expected = 0.f;
    for (int k = 0; k < 64; ++k) expected += coverage((x + (k + 0.5f) / 64.f) / 8.f - 4.f) / 64.f;
    for (int y = 0; y < 8; ++y) {
      const float r = value(img, "beauty", x, y, 0), a = value(img, "beauty", x, y, 3);
      worst = std::max(worst, std::fabs(r - expected));
      EXPECT_NEAR(r, expected, 0.05f) << x << "," << y;
      EXPECT_NEAR(a, expected, 0.05f) << x << "," << y;  // alpha is the coverage too
    }
  }
  EXPECT_GT(worst, 0.f);  // the blur is sampled, not a closed form
  // Data passes are of the shutter's middle: the card then spans x = -2..2 exactly.
  EXPECT_EQ(value(img, "instance_id", 47, 3), 1.f);  // u = 1.94
  EXPECT_EQ(value(img, "instance_id", 48, 3), 0.f);  // u = 2.06
  EXPECT_EQ(value(img, "instance_id", 16, 3), 1.f);  // u = -1.94
  EXPECT_EQ(value(img, "instance_id", 15, 3), 0.f);
}

TEST(MotionBlur, BitIdenticalAcrossThreadsTileOrderAndRegions) {
  // A lit, moving, blurred sphere with shadows over a floor: every ray kind flies at times.
  SceneFile shot = shotOf(R"({"options": {"width": 40, "height": 30, "samples": 4,
      "tile_size": 8, "motion_blur": {"enabled": true, "steps": 4}},
    "camera": {"eye": {"keys": [[0, [0, 1, 4]], [2, [0.4, 1.2, 4]]]}, "target": [0, 0.5, 0]},
    "lights": [{"name": "key", "type": "rect", "position": [0, 3, 1], "samples": 4}],
    "shaders": [{"name": "ao", "type": "mib_amb_occlusion", "params": {"samples": 4}}],
    "objects": [{"name": "ball", "type": "sphere", "radius": 0.5},
                {"name": "floor", "type": "quad", "size": [6, 6]}],
    "instances": [{"name": "ball", "object": "ball", "transform": {"translate":
                    {"keys": [[0, [-1, 0.5, 0]], [2, [1, 0.5, 0]]]}}},
                  {"name": "floor", "object": "floor"}],
    "outputs": {"passes": ["beauty", "lighting", "data", "motion"]}})");
  RenderImage one = renderFrame(shot, 1, RenderJobOptions{std::nullopt, 1, false, false});
  RenderImage two = renderFrame(shot, 1, RenderJobOptions{std::nullopt, 2, true, false});
  Region r{9, 5, 29, 21};
  RenderImage part = renderFrame(shot, 1, RenderJobOptions{r, 2, false, false});
  ASSERT_EQ(one.layers.size(), two.layers.size());
  for (size_t i = 0; i < one.layers.size(); ++i) {
    EXPECT_TRUE(bitIdentical(one.layers[i].pixels, two.layers[i].pixels)) << one.layers[i].name;
    const size_t ch = one.layers[i].channels.size();
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x)
        for (size_t c = 0; c < ch; ++c)
          ASSERT_EQ(one.layers[i].pixels[(size_t(y) * 40 + x) * ch + c],
                    part.layers[i].pixels[(size_t(y - r.y0) * 20 + (x - r.x0)) * ch + c])
              << one.layers[i].name << " " << x << "," << y;
  }
  // Lighting passes still add up to beauty with blur on.
  const char* lighting[] = {"ambient",           "diffuse",           "specular", "indirect",
                            "glossy_reflection", "glossy_refraction", "emission", "background"};
  float maxBeauty = 0.f;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      float sum = 0.f;
      for (const char* l : lighting) sum += value(one, l, x, y, 0);
      maxBeauty = std::max(maxBeauty, value(one, "beauty", x, y, 0));
      EXPECT_NEAR(value(one, "beauty", x, y, 0), sum, 1e-5f);
    }
  EXPECT_GT(maxBeauty, 0.1f);
}

TEST(ShotBuilder, LaterFramesEqualAFreshBuild) {
  // The camera, an instance, a light's intensity and a shader colour all move.
  SceneFile shot = shotOf(R"({"options": {"width": 32, "height": 24, "samples": 2},
    "camera": {"eye": {"keys": [[1, [0, 1, 4]], [4, [1, 1, 4]]]}, "target": [0, 0.5, 0]},
    "lights": [{"name": "key", "type": "point", "position": [1, 3, 2],
                "intensity": {"keys": [[1, 4], [4, 1]]}}],
    "shaders": [{"name": "paint", "type": "mib_illum_phong", "params": {
      "diffuse": {"keys": [[1, [0.8, 0.2, 0.2]], [4, [0.2, 0.2, 0.8]]]}, "mode": 4}}],
    "materials": [{"name": "paint", "surface": "paint"}],
    "objects": [{"name": "ball", "type": "sphere", "radius": 0.5},
                {"name": "floor", "type": "quad", "size": [6, 6]}],
    "instances": [{"name": "ball", "object": "ball", "material": "paint", "transform":
                    {"translate": {"keys": [[1, [-1, 0.5, 0]], [4, [1, 0.5, 0]]]}}},
                  {"name": "floor", "object": "floor"}],
    "outputs": {"passes": ["beauty", "lighting", "data", "motion", "motion_back"]}})");
  ShotBuilder builder(builtinShaders());
  SceneDesc first = shot.at(1);
  BuiltScene built = builder.build(first, frameMotion(shot, first, true));
  RenderImage updated;
  for (int frame : {2, 3}) {
    SceneDesc desc = shot.at(frame);
    builder.update(built, desc, frameMotion(shot, desc, true), true);
    updated = renderBuiltScene(desc, built, {}).image;
  }
  RenderImage fresh = renderFrame(shot, 3);
  ASSERT_EQ(updated.layers.size(), fresh.layers.size());
  for (size_t i = 0; i < fresh.layers.size(); ++i)
    EXPECT_TRUE(bitIdentical(updated.layers[i].pixels, fresh.layers[i].pixels))
        << fresh.layers[i].name;
  // And frame 3 differs from frame 1: the update did change the scene.
  RenderImage one = renderFrame(shot, 1);
  EXPECT_FALSE(bitIdentical(layer(one, "beauty").pixels, layer(fresh, "beauty").pixels));
  EXPECT_EQ(fresh.metadata.ints.at("passforge/frame"), 3);
  EXPECT_EQ(fresh.metadata.strings.at("passforge/sceneHash"), shot.at(3).sceneHash);
  EXPECT_EQ(fresh.metadata.rationals.at("framesPerSecond"), (std::array<int, 2>{24, 1}));
}

}  // namespace
}  // namespace pf

namespace pf {
namespace {

TEST(ShotBuilder, BlurredFramesUpdatedPastTheLastKeyEqualFreshBuilds) {
  // Moving until frame 3, so blurred through frame 3 (its shutter opens at 2.75) and still
  // at frame 4: by update, the instance's time steps go from 3 to 1 and the camera's
  // shutter cameras away.
  SceneFile shot = shotOf(R"({"options": {"width": 24, "height": 16, "samples": 4,
      "motion_blur": {"enabled": true}},
    "camera": {"eye": {"keys": [[1, [0, 1, 4]], [3, [0.5, 1, 4]]]}, "target": [0, 0.5, 0]},
    "lights": [{"name": "key", "type": "point", "position": [1, 3, 2]}],
    "objects": [{"name": "ball", "type": "sphere", "radius": 0.5},
                {"name": "floor", "type": "quad", "size": [6, 6]}],
    "instances": [{"name": "ball", "object": "ball", "transform":
                    {"rotate": {"keys": [[1, [0, 0, 0]], [3, [0, 90, 0]]]},
                     "translate": {"keys": [[1, [-1, 0.5, 0]], [3, [1, 0.5, 0]]]}}},
                  {"name": "floor", "object": "floor"}],
    "outputs": {"passes": ["beauty", "lighting", "data", "motion"]}})");
  ShotBuilder builder(builtinShaders());
  SceneDesc first = shot.at(1);
  BuiltScene built = builder.build(first, frameMotion(shot, first, true));
  for (int frame : {2, 3, 4}) {
    SceneDesc desc = shot.at(frame);
    builder.update(built, desc, frameMotion(shot, desc, true), false);
    EXPECT_EQ(built.scene->motionBlurred(), frame < 4) << frame;  // 3 opens at 2.75
    RenderImage updated = renderBuiltScene(desc, built, {}).image;
    RenderImage fresh = renderFrame(shot, frame);
    for (size_t i = 0; i < fresh.layers.size(); ++i)
      EXPECT_TRUE(bitIdentical(updated.layers[i].pixels, fresh.layers[i].pixels))
          << "frame " << frame << " " << fresh.layers[i].name;
  }
}

}  // namespace
}  // namespace pf
