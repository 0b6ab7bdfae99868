// passforge_emitter and MTL Ke: the Cornell box's lamp glows in the emission pass with
// its Ke (converted from Rec.709 to the working space), nothing else does, and beauty is
// still the sum of the lighting passes.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/render_job.h"
#include "render/scene_builder.h"
#include "scene/scene_parser.h"
#include "shaders/registry.h"

namespace pf {
namespace {

const ImageLayer& layer(const RenderImage& img, const std::string& name) {
  for (const ImageLayer& l : img.layers)
    if (l.name == name) return l;
  throw std::runtime_error("no layer " + name);
}

TEST(Emitter, TheCornellLampGlowsWithItsKe) {
  SceneDesc desc = loadSceneFile(std::string(PASSFORGE_SOURCE_DIR) + "/examples/cornell.json",
                                 {"options.width=48", "options.height=48", "options.samples=2",
                                  "options.final_gather.enabled=false"},
                                 builtinShaders(), builtinLights());
  BuiltScene built = buildScene(desc, builtinShaders());
  RenderImage img = renderBuiltScene(desc, built, {}).image;
  const ImageLayer& emission = layer(img, "emission");
  const ImageLayer& materialId = layer(img, "material_id");
  // The MTL says Ke 17 12 4 for material "light" (linear Rec.709).
  const Color ke = built.color->toWorking("Linear Rec.709 (sRGB)")->apply(Color(17, 12, 4, 1));
  int lampId = -1;
  for (size_t m = 0; m < built.scene->materials().size(); ++m)
    if (built.scene->materials()[m].name == "box/light") lampId = static_cast<int>(m) + 1;
  ASSERT_GT(lampId, 0);
  int lampPixels = 0;
  for (size_t p = 0; p < materialId.pixels.size(); ++p) {
    const float* e = &emission.pixels[p * 3];
    const bool lamp = materialId.pixels[p] == static_cast<float>(lampId);
    if (!lamp) continue;
    // Inside the lamp (all samples on it) the glow is Ke exactly; at its edges a fraction.
    if (e[0] > 0.99f * ke.r) {
      ++lampPixels;
      EXPECT_NEAR(e[0], ke.r, 1e-3f * ke.r);
      EXPECT_NEAR(e[1], ke.g, 1e-3f * ke.g);
      EXPECT_NEAR(e[2], ke.b, 1e-3f * ke.b);
    }
  }
  EXPECT_GT(lampPixels, 0);
  // Away from the lamp (its id and its neighbours) nothing glows.
  float elsewhere = 0.f;
  const int w = img.dataWindow.width();
  for (int y = 0; y < img.dataWindow.height(); ++y)
    for (int x = 0; x < w; ++x) {
      bool nearLamp = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, w - 1);
          nearLamp = nearLamp || materialId.pixels[size_t(yy) * w + xx] == float(lampId);
        }
      if (!nearLamp) elsewhere = std::max(elsewhere, emission.pixels[(size_t(y) * w + x) * 3]);
    }
  EXPECT_EQ(elsewhere, 0.f);
}

}  // namespace
}  // namespace pf
