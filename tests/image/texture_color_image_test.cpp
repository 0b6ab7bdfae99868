// OCIO through a real render: an sRGB texture value of 0.5 feeding a lambert's
// ambient and diffuse renders as the working-space value the config defines
// (computed here with OCIO directly from the config the render loaded).
//
// Tolerance 5e-4 relative: converted textures are cached as half floats
// (11-bit mantissa, rounding error <= 2^-11 relative).
#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "image/render_helpers.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

namespace fs = std::filesystem;
namespace OCIO = OCIO_NAMESPACE;
using imagetest::nearRel;
using json = nlohmann::json;

// A 16x16 orthographic view straight down on a quad of `size` lit by a
// directional light from above (dot(N, L) = 1, so diffuse = the texture),
// shaded by `shaders` whose node "surface" is the material.
json planeUnderSun(float size, json shaders) {
  return {{"options", {{"width", 16}, {"height", 16}, {"samples", 1}}},
          {"camera",
           {{"projection", "orthographic"},
            {"eye", {0, 5, 0}},
            {"target", {0, 0, 0}},
            {"up", {0, 0, -1}},
            {"ortho_height", 2}}},
          {"lights", {{{"name", "sun"}, {"type", "directional"}, {"direction", {0, -1, 0}}}}},
          {"shaders", std::move(shaders)},
          {"materials", {{{"name", "m"}, {"surface", "surface"}}}},
          {"objects", {{{"name", "plane"}, {"type", "quad"}, {"size", {size, size}}}}},
          {"instances", {{{"name", "plane"}, {"object", "plane"}, {"material", "m"}}}},
          {"outputs", {{"passes", {"beauty", "lighting"}}}}};
}

class TextureColorImage : public ::testing::Test {
 protected:
  void SetUp() override {
    // The converted textures are cached here instead of the user's cache.
    ASSERT_EQ(setenv("XDG_CACHE_HOME", (dir_ / "cache").c_str(), 1), 0);
  }
  void TearDown() override {
    unsetenv("XDG_CACHE_HOME");
  }
  test::TempDir tempDir_{"pf-texcolor-"};
  const fs::path dir_ = tempDir_.path();
};

TEST_F(TextureColorImage, SrgbHalfGrayRendersAsTheConfigsWorkingSpaceValue) {
  // A float TIFF holds exactly 0.5; the config's file rules make .tif sRGB - Texture.
  OIIO::ImageBuf tex(OIIO::ImageSpec(16, 16, 3, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::fill(tex, {0.5f, 0.5f, 0.5f});
  ASSERT_TRUE(tex.write((dir_ / "gray.tif").string())) << tex.geterror();

  json scene = planeUnderSun(
      4, {{{"name", "tex"}, {"type", "texture_lookup"}, {"params", {{"file", "gray.tif"}}}},
          {{"name", "surface"},
           {"type", "mib_illum_lambert"},
           {"params",
            {{"ambience", {1, 1, 1}},
             {"ambient", {{"connect", "tex"}}},
             {"diffuse", {{"connect", "tex"}}},
             {"mode", 4}}}}});
  auto r = imagetest::render(scene, dir_.string());

  // What the config says 0.5 in sRGB - Texture is in its scene_linear space.
  OCIO::ConstConfigRcPtr config =
      OCIO::Config::CreateFromFile(r->built.color->configPath().c_str());
  OCIO::ConstCPUProcessorRcPtr cpu =
      config->getProcessor("sRGB - Texture", OCIO::ROLE_SCENE_LINEAR)->getDefaultCPUProcessor();
  float expected[3] = {0.5f, 0.5f, 0.5f};
  cpu->applyRGB(expected);
  // Not an identity: about the sRGB decoding of 0.5 (0.2140), gray stays gray.
  for (float v : expected) EXPECT_NEAR(v, 0.2140, 2e-3);

  for (int y = 0; y < r->height(); ++y)
    for (int x = 0; x < r->width(); ++x)
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(nearRel(r->at("ambient", x, y, c), expected[c], 5e-4, 0)) << x << "," << y;
        EXPECT_TRUE(nearRel(r->at("diffuse", x, y, c), expected[c], 5e-4, 0)) << x << "," << y;
        EXPECT_TRUE(nearRel(r->at("beauty", x, y, c), 2 * expected[c], 5e-4, 0)) << x << "," << y;
      }
}

// Mip-mapped filtering: a 1-texel checkerboard seen from far enough that each
// pixel covers 32x32 texels. The camera pixel's footprint selects a coarse mip
// level, so every pixel is the checker's mean 0.5; a lookup at the finest level
// returns the bicubic blend of a few texels (measured 0.445 to 0.555).
TEST_F(TextureColorImage, DistantCheckerboardFiltersToItsMean) {
  const int n = 512;
  OIIO::ImageBuf tex(OIIO::ImageSpec(n, n, 1, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      float v = static_cast<float>((x + y) % 2);
      tex.setpixel(x, y, &v);
    }
  ASSERT_TRUE(tex.write((dir_ / "checker.exr").string())) << tex.geterror();

  json scene = planeUnderSun(2, {{{"name", "tex"},
                                  {"type", "texture_lookup"},
                                  {"params", {{"file", "checker.exr"}, {"colorspace", "Raw"}}}},
                                 {{"name", "surface"},
                                  {"type", "mib_illum_lambert"},
                                  {"params", {{"diffuse", {{"connect", "tex"}}}, {"mode", 4}}}}});
  auto r = imagetest::render(scene, dir_.string());
  // Tolerance 0.01: the box-filtered mip levels at and above the footprint
  // average whole 2x2 checks to exactly 0.5 (half-float cache: 0.5 is exact).
  for (int y = 0; y < r->height(); ++y)
    for (int x = 0; x < r->width(); ++x)
      EXPECT_NEAR(r->at("diffuse", x, y, 0), 0.5f, 0.01f) << x << "," << y;
}

}  // namespace
}  // namespace pf
