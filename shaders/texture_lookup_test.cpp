// TextureCache and the texture_lookup node: color textures arrive in the
// working space (bundled ACEScg config), data textures stay raw, lookups are
// oriented, wrapped and mip-filtered, and bad files are load errors naming them.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/color_manager.h"
#include "io/texture_cache.h"
#include "shaders/registry.h"
#include "shaders/testing/mock_scene.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

namespace fs = std::filesystem;
using testing::Arg;

// The sRGB transfer function, decoded (IEC 61966-2-1).
double srgbToLinear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

class TextureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ColorSettings settings;
    settings.configPath = std::string(PASSFORGE_SOURCE_DIR) + "/config/passforge.ocio";
    color_ = ColorManager::load(settings);
    cache_ = std::make_unique<TextureCache>(*color_, dir_ / "cache");
  }
  void TearDown() override { cache_.reset(); }

  // A uniform image of `value` in every channel.
  std::string writeUniform(const std::string& name, float value, OIIO::TypeDesc type,
                           int channels = 3) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(8, 8, channels, type));
    std::vector<float> v(static_cast<size_t>(channels), value);
    OIIO::ImageBufAlgo::fill(buf, v);
    return write(buf, name);
  }
  std::string write(const OIIO::ImageBuf& buf, const std::string& name) {
    std::string path = (dir_ / name).string();
    EXPECT_TRUE(buf.write(path)) << buf.geterror();
    return path;
  }
  Color lookupCenter(int handle) {
    return cache_->lookup(handle, Vec2(0.5f, 0.5f), TextureLookupOptions());
  }

  std::unique_ptr<Shader> node(const std::map<std::string, Arg>& args,
                               const std::string& sceneDirectory = "") {
    ShaderBuildContext build;
    build.textures = cache_.get();
    build.color = color_.get();
    build.sceneDirectory = sceneDirectory;
    return builtinShader("texture_lookup")
        .create(testing::makeInputs(builtinShader("texture_lookup"), args, "wood_tex"), build);
  }

  test::TempDir tempDir_{"pf-texture-"};
  const fs::path dir_ = tempDir_.path();
  std::unique_ptr<ColorManager> color_;
  std::unique_ptr<TextureCache> cache_;
};

TEST_F(TextureTest, SrgbGrayLooksUpAsTheWorkingSpaceLinearValue) {
  ASSERT_EQ(color_->workingSpace(), "ACEScg");
  // 16 bits hold 0.5 to 1e-5: the neutral gray is 0.214041 in any linear space.
  int h = cache_->acquire(writeUniform("gray16.png", 0.5f, OIIO::TypeDesc::UINT16), "", false);
  EXPECT_EQ(cache_->sourceColorSpace(h), "sRGB - Texture");  // the config's file rule
  Color c = lookupCenter(h);
  const double expected = srgbToLinear(32768.0 / 65535.0);
  EXPECT_NEAR(expected, 0.214041, 1e-5);
  EXPECT_NEAR(c.r, expected, 1e-3);
  EXPECT_NEAR(c.g, expected, 1e-3);
  EXPECT_NEAR(c.b, expected, 1e-3);
  EXPECT_FLOAT_EQ(c.a, 1.f);
}

TEST_F(TextureTest, EightBitSrgbDecodesTheStoredCode) {
  int h = cache_->acquire(writeUniform("gray8.png", 0.5f, OIIO::TypeDesc::UINT8), "", false);
  Color c = lookupCenter(h);
  EXPECT_NEAR(c.g, srgbToLinear(128.0 / 255.0), 1e-3);
  EXPECT_GT(std::abs(c.g - 0.5f), 0.2f);  // not looked up raw
}

TEST_F(TextureTest, DataTexturesAndRawSpacesStayRaw) {
  std::string path = writeUniform("mask.png", 0.5f, OIIO::TypeDesc::UINT16, 1);
  int asData = cache_->acquire(path, "", true);
  int asRaw = cache_->acquire(path, "raw", false);
  for (int h : {asData, asRaw}) {
    Color c = lookupCenter(h);
    EXPECT_NEAR(c.r, 0.5f, 1e-4f);
    EXPECT_NEAR(c.g, 0.5f, 1e-4f);  // one channel reads as gray
    EXPECT_NEAR(c.b, 0.5f, 1e-4f);
    EXPECT_FLOAT_EQ(c.a, 1.f);
    EXPECT_EQ(cache_->sourceColorSpace(h), "");
  }
}

TEST_F(TextureTest, ExplicitColorSpaceOverridesTheFileRules) {
  int h = cache_->acquire(writeUniform("linear.png", 0.5f, OIIO::TypeDesc::UINT16),
                          "Linear Rec.709 (sRGB)", false);
  Color c = lookupCenter(h);
  EXPECT_NEAR(c.r, 0.5f, 1e-3f);  // a neutral stays neutral from linear Rec.709 to ACEScg
  EXPECT_NEAR(c.b, 0.5f, 1e-3f);
}

TEST_F(TextureTest, SaturatedColorIsConvertedToAp1Primaries) {
  OIIO::ImageBuf red(OIIO::ImageSpec(4, 4, 3, OIIO::TypeDesc::FLOAT));
  const float rgb[3] = {1.f, 0.f, 0.f};
  OIIO::ImageBufAlgo::fill(red, rgb);
  int r = cache_->acquire(write(red, "red709.exr"), "", false);  // rule: Linear Rec.709
  Color c = lookupCenter(r);
  // Rec.709 red in ACEScg (the sRGB -> AP1 matrix's first column, Bradford D65 -> D60).
  EXPECT_NEAR(c.r, 0.6131, 2e-3);
  EXPECT_NEAR(c.g, 0.0701, 2e-3);
  EXPECT_NEAR(c.b, 0.0206, 2e-3);
}

TEST_F(TextureTest, MissingTextureIsALoadErrorNamingTheFile) {
  const std::string missing = (dir_ / "no_such_wood.jpg").string();
  try {
    node({{"file", testing::text(missing)}});
    ADD_FAILURE() << "missing texture accepted";
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find(missing), std::string::npos) << what;
    EXPECT_NE(what.find("wood_tex"), std::string::npos) << what;
  }
}

TEST_F(TextureTest, UnreadableTextureIsALoadErrorNamingTheFile) {
  const std::string bad = (dir_ / "broken.png").string();
  std::ofstream(bad) << "this is not a png";
  try {
    cache_->acquire(bad, "", false);
    ADD_FAILURE() << "unreadable texture accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

TEST_F(TextureTest, UnknownColorSpaceNamesTheFile) {
  std::string path = writeUniform("g.png", 0.5f, OIIO::TypeDesc::UINT8);
  try {
    cache_->acquire(path, "Not A Space", false);
    ADD_FAILURE() << "unknown space accepted";
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("Not A Space"), std::string::npos) << what;
  }
}

TEST_F(TextureTest, CachedFilesAreTiledMipMappedAndReused) {
  std::string path = writeUniform("gray.png", 0.5f, OIIO::TypeDesc::UINT8);
  int a = cache_->acquire(path, "", false);
  EXPECT_EQ(cache_->acquire(path, "", false), a);
  const std::string cached = cache_->cachedFile(a);
  EXPECT_EQ(fs::path(cached).parent_path(), dir_ / "cache");
  OIIO::ImageBuf file(cached);
  ASSERT_TRUE(file.init_spec(cached, 0, 0)) << file.geterror();
  EXPECT_GT(file.spec().tile_width, 0);
  EXPECT_EQ(file.nmiplevels(), 4);  // 8, 4, 2, 1
  EXPECT_EQ(file.spec().format, OIIO::TypeDesc::HALF);
  EXPECT_EQ(file.spec().get_string_attribute("passforge/colorSpace"), "ACEScg");

  // Another cache on the same directory reuses the file; a changed source does not.
  TextureCache second(*color_, dir_ / "cache");
  EXPECT_EQ(second.cachedFile(second.acquire(path, "", false)), cached);
  EXPECT_NE(second.cachedFile(second.acquire(path, "raw", false)), cached);
  fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(5));
  EXPECT_NE(second.cachedFile(second.acquire(path, "", false)), cached);
  // No temp files are left behind.
  for (const auto& entry : fs::directory_iterator(dir_ / "cache"))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

// A 2x2 image: top row red, green; bottom row blue, white.
std::string writeQuadrants(const fs::path& dir) {
  OIIO::ImageBuf buf(OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::UINT8));
  const float colors[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (int i = 0; i < 4; ++i) buf.setpixel(i % 2, i / 2, colors[i]);
  std::string path = (dir / "quadrants.png").string();
  EXPECT_TRUE(buf.write(path));
  return path;
}

TEST_F(TextureTest, NodeOrientationWrapAndRelativePaths) {
  writeQuadrants(dir_);
  const std::string sceneDirectory = dir_.string();
  testing::MockScene mock;
  ShadingContext ctx(mock, SampleKey::forPixel(0, 0), 0);
  ctx.hit = testing::facingHit();
  auto at = [&](const std::string& wrap, float u, float v) {
    auto tex = node({{"file", testing::text("quadrants.png")},
                     {"data", testing::literal(ParamValue::ofBoolean(true))},
                     {"filter", testing::text("closest")},
                     {"wrap", testing::text(wrap)}},
                    sceneDirectory);
    ctx.hit.uv = Vec2(u, v);
    return tex->eval(ctx);
  };
  auto expectRgb = [](Color c, float r, float g, float b) {
    EXPECT_NEAR(c.r, r, 1e-4f);
    EXPECT_NEAR(c.g, g, 1e-4f);
    EXPECT_NEAR(c.b, b, 1e-4f);
  };
  // uv (0, 0) is the bottom-left of the image.
  expectRgb(at("periodic", 0.25f, 0.25f), 0, 0, 1);
  expectRgb(at("periodic", 0.75f, 0.75f), 0, 1, 0);
  expectRgb(at("periodic", 0.25f, 0.75f), 1, 0, 0);
  expectRgb(at("periodic", 1.25f, 0.25f), 0, 0, 1);
  expectRgb(at("clamp", 1.25f, 0.25f), 1, 1, 1);
  expectRgb(at("mirror", 1.25f, 0.25f), 1, 1, 1);
  expectRgb(at("black", 1.25f, 0.25f), 0, 0, 0);

  // uv_scale / uv_offset map (0.1, 0.1) into the top-right quadrant.
  auto scaled = node({{"file", testing::text("quadrants.png")},
                      {"data", testing::literal(ParamValue::ofBoolean(true))},
                      {"filter", testing::text("closest")},
                      {"uv_scale", testing::vector(2.f, 2.f, 0.f)},
                      {"uv_offset", testing::vector(0.5f, 0.5f, 0.f)}},
                     sceneDirectory);
  ctx.hit.uv = Vec2(0.1f, 0.1f);
  expectRgb(scaled->eval(ctx), 0, 1, 0);
}

TEST_F(TextureTest, InvalidOptionsAreLoadErrors) {
  std::string path = writeUniform("o.png", 0.5f, OIIO::TypeDesc::UINT8);
  for (auto [param, value] : {std::pair{"wrap", "repeat"}, std::pair{"filter", "gaussian"},
                              std::pair{"projection", "spherical"}}) {
    try {
      node({{"file", testing::text(path)}, {param, testing::text(value)}});
      ADD_FAILURE() << param << " " << value << " accepted";
    } catch (const InputError& e) {
      std::string what = e.what();
      EXPECT_NE(what.find(value), std::string::npos) << what;
      EXPECT_NE(what.find("wood_tex"), std::string::npos) << what;
    }
  }
}

TEST_F(TextureTest, FootprintDerivativesSelectFilteredMipLevels) {
  OIIO::ImageBuf checker(OIIO::ImageSpec(64, 64, 1, OIIO::TypeDesc::UINT8));
  const float black[1] = {0.f}, white[1] = {1.f};
  OIIO::ImageBufAlgo::checker(checker, 1, 1, 1, black, white);
  int h = cache_->acquire(write(checker, "checker.png"), "", true);
  TextureLookupOptions closest;
  closest.filter = TextureFilter::Closest;
  float sharp = cache_->lookup(h, Vec2(0.5f / 64.f, 0.5f / 64.f), closest).r;
  EXPECT_TRUE(sharp == 0.f || sharp == 1.f) << sharp;
  // A footprint of a quarter of the texture averages the checks.
  float blurred =
      cache_->lookup(h, Vec2(0.5f, 0.5f), TextureLookupOptions(), 0.25f, 0.f, 0.f, 0.25f).r;
  EXPECT_NEAR(blurred, 0.5f, 0.02f);
}

TEST_F(TextureTest, OneTextureFeedsAmbientAndDiffuse) {
  std::string path = writeUniform("albedo.png", 0.5f, OIIO::TypeDesc::UINT16);
  auto tex = node({{"file", testing::text(path)}});
  testing::MockScene scene;
  scene.addLight(std::make_unique<testing::FixedLight>(Vec3(0.f, 0.f, 1.f), Color(1.f, 1.f, 1.f)));
  ShadingContext ctx(scene, SampleKey::forPixel(0, 0), 0);
  ctx.hit = testing::facingHit();
  TermSink sink;
  ctx.setTermSink(&sink);
  ShaderBuildContext build;
  build.lightCount = 1;
  const ShaderType& lambert = builtinShader("mib_illum_lambert");
  auto material = lambert.create(
      testing::makeInputs(lambert, {{"ambience", testing::color(0.25f, 0.25f, 0.25f)},
                                    {"ambient", testing::linked(tex.get())},
                                    {"diffuse", testing::linked(tex.get())},
                                    {"mode", testing::integer(4)}}),
      build);
  material->eval(ctx);
  EXPECT_NEAR(sink.get(Term::Ambient).g, 0.25 * 0.214041, 1e-3);
  EXPECT_NEAR(sink.get(Term::Diffuse).g, 0.214041, 1e-3);
}

}  // namespace
}  // namespace pf
