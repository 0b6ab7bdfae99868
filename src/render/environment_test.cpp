// Environments: the lat-long orientation convention, lookups through the
// texture cache (OCIO input conversion, intensity, rotation), constant and
// none, the passforge_environment node, and the camera background.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "io/color_manager.h"
#include "io/texture_cache.h"
#include "render/environment.h"
#include "render/latlong_environment.h"
#include "render/latlong_map.h"
#include "render/render_job.h"
#include "scene/scene_parser.h"
#include "shaders/registry.h"
#include "shaders/testing/mock_scene.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

TEST(LatLongCoordinates, ImageCenterIsMinusZAndPlusXIsToTheRight) {
  auto near = [](Vec2 a, float s, float t) {
    EXPECT_NEAR(a.x, s, 1e-6f);
    EXPECT_NEAR(a.y, t, 1e-6f);
  };
  near(latLongCoordinates(Vec3(0, 0, -1), 0.f), 0.5f, 0.5f);
  near(latLongCoordinates(Vec3(1, 0, 0), 0.f), 0.75f, 0.5f);
  near(latLongCoordinates(Vec3(-1, 0, 0), 0.f), 0.25f, 0.5f);
  EXPECT_NEAR(std::fmod(latLongCoordinates(Vec3(0, 0, 1), 0.f).x, 1.f), 0.f, 1e-6f);
  EXPECT_NEAR(latLongCoordinates(Vec3(0, 1, 0), 0.f).y, 0.f, 1e-6f);   // top row: +Y
  EXPECT_NEAR(latLongCoordinates(Vec3(0, -1, 0), 0.f).y, 1.f, 1e-6f);  // bottom row: -Y
  // 45 degrees up toward -Z: a quarter of the way down.
  near(latLongCoordinates(Vec3(0, 1, -1), 0.f), 0.5f, 0.25f);
  // Rotating by +90 degrees about +Y (right-handed) turns the image center to -X.
  near(latLongCoordinates(Vec3(-1, 0, 0), 90.f), 0.5f, 0.5f);
  near(latLongCoordinates(Vec3(0, 0, -1), 90.f), 0.75f, 0.5f);
  near(latLongCoordinates(Vec3(1, 0, 0), -90.f), 0.5f, 0.5f);
}

class EnvironmentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ColorSettings settings;
    settings.configPath = std::string(PASSFORGE_SOURCE_DIR) + "/config/passforge.ocio";
    color_ = ColorManager::load(settings);
    cache_ = std::make_unique<TextureCache>(*color_, dir_ / "cache");
  }
  void TearDown() override { cache_.reset(); }

  // A 64x32 float image whose R, G hold the texel center's (s, t), B 0.25.
  std::string writeCoordinateMap() {
    const int w = 64, h = 32;
    OIIO::ImageBuf buf(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float v[3] = {(x + 0.5f) / w, (y + 0.5f) / h, 0.25f};
        buf.setpixel(x, y, v);
      }
    std::string path = (dir_ / "coords.exr").string();
    EXPECT_TRUE(buf.write(path)) << buf.geterror();
    return path;
  }

  Color lookup(const Shader& env, Vec3 dir) {
    ShadingContext ctx(scene_, SampleKey{1}, 0);
    ctx.hit.I = normalize(dir);
    return env.eval(ctx);
  }

  test::TempDir tempDir_{"pf-environment-"};
  const fs::path dir_ = tempDir_.path();
  std::unique_ptr<ColorManager> color_;
  std::unique_ptr<TextureCache> cache_;
  testing::MockScene scene_;
};

TEST_F(EnvironmentTest, LatLongLooksUpTheImageAlongTheDirection) {
  EnvironmentDesc desc;
  desc.type = "latlong";
  desc.file = writeCoordinateMap();
  desc.colorSpace = "raw";  // keep the coordinates unconverted
  auto env = makeEnvironmentShader(desc, *color_, "", cache_.get());
  for (Vec3 d :
       {Vec3(0, 0, -1), Vec3(1, 0.3f, -1), Vec3(-1, -0.5f, -0.2f), Vec3(0.4f, 0.8f, 0.3f)}) {
    Vec2 st = latLongCoordinates(d, 0.f);
    Color c = lookup(*env, d);
    EXPECT_NEAR(c.r, st.x, 2e-3f) << d;
    EXPECT_NEAR(c.g, st.y, 2e-3f) << d;
    EXPECT_NEAR(c.b, 0.25f, 1e-4f);
    EXPECT_EQ(c.a, 1.f);
  }
  // Rotation and intensity.
  desc.rotationDegrees = 90.f;
  desc.intensity = 2.f;
  auto rotated = makeEnvironmentShader(desc, *color_, "", cache_.get());
  Color c = lookup(*rotated, Vec3(-1, 0, 0));  // the image center now faces -X
  EXPECT_NEAR(c.r, 2.f * 0.5f, 4e-3f);
  EXPECT_NEAR(c.g, 2.f * 0.5f, 4e-3f);
  EXPECT_NEAR(c.b, 2.f * 0.25f, 2e-4f);
}

TEST_F(EnvironmentTest, LatLongGoesThroughTheTextureInputConversion) {
  OIIO::ImageBuf buf(OIIO::ImageSpec(16, 8, 3, OIIO::TypeDesc::FLOAT));
  const float red[3] = {1.f, 0.2f, 0.1f};
  OIIO::ImageBufAlgo::fill(buf, red);
  std::string path = (dir_ / "red.exr").string();
  ASSERT_TRUE(buf.write(path));
  EnvironmentDesc desc;
  desc.type = "latlong";
  desc.file = "red.exr";  // relative: against the scene directory
  desc.intensity = 3.f;
  auto env = makeEnvironmentShader(desc, *color_, dir_.string(), cache_.get());
  // .exr files are Linear Rec.709 by the bundled config's file rules; the working space is ACEScg.
  Color expected = color_->toWorking("Linear Rec.709 (sRGB)")->apply(Color(1.f, 0.2f, 0.1f)) * 3.f;
  ASSERT_GT(std::abs(expected.g - 3.f * 0.2f), 0.05f);  // the conversion is not a no-op
  Color c = lookup(*env, Vec3(0.3f, 0.2f, 1.f));
  EXPECT_NEAR(c.r, expected.r, 3e-3f * expected.r);
  EXPECT_NEAR(c.g, expected.g, 3e-3f * expected.g);
  EXPECT_NEAR(c.b, expected.b, 3e-3f * expected.b);
}

TEST_F(EnvironmentTest, ConstantAndNone) {
  EnvironmentDesc desc;
  desc.type = "constant";
  desc.color = Color(0.5f, 0.25f, 1.f, 0.f);
  desc.intensity = 2.f;
  auto env = makeEnvironmentShader(desc, *color_, "", nullptr);
  Color c = lookup(*env, Vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(c.r, 1.f);
  EXPECT_FLOAT_EQ(c.g, 0.5f);
  EXPECT_FLOAT_EQ(c.b, 2.f);
  EXPECT_EQ(c.a, 1.f);
  desc.type = "none";
  Color none = lookup(*makeEnvironmentShader(desc, *color_, "", nullptr), Vec3(0, 1, 0));
  EXPECT_EQ(none.a, 0.f);
  EXPECT_TRUE(none.isBlack());
}

TEST_F(EnvironmentTest, MissingFileIsAnInputErrorNamingIt) {
  EnvironmentDesc desc;
  desc.type = "latlong";
  desc.file = (dir_ / "nope.exr").string();
  try {
    makeEnvironmentShader(desc, *color_, "", cache_.get());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.exr"), std::string::npos) << e.what();
  }
}

// The in-memory lookup against the TextureSystem lookup it replaces (the finest level,
// bilinear, periodic in s and t) on a real HDR map, along random directions. They agree
// everywhere except within half a texel row of a pole, where the old lookup wrapped t
// and blended in the opposite pole's row and the new one clamps.
TEST_F(EnvironmentTest, LatLongAgreesWithTheTextureSystemLookup) {
  const std::string studio = std::string(PASSFORGE_SHARED_DIR) + "/envmaps/studio.exr";
  if (!fs::exists(studio)) GTEST_SKIP() << "no " << studio;
  const int handle = cache_->acquire(studio, "", false);
  std::shared_ptr<const RgbImage> image = cache_->finestLevelRgb(handle);
  ASSERT_EQ(image->width, 1024);
  ASSERT_EQ(image->height, 512);
  EXPECT_EQ(cache_->finestLevelRgb(handle), image);  // one copy, shared
  const LatLongMap map(image);
  TextureLookupOptions previous;
  previous.wrap = TextureWrap::Periodic;
  previous.filter = TextureFilter::Bilinear;
  uint32_t state = 12345;
  auto uniform = [&state] {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24);
  };
  const float halfRow = 0.5f / float(image->height);
  float maxRelative = 0.f;
  int compared = 0;
  for (int i = 0; i < 20000; ++i) {
    const float y = 2.f * uniform() - 1.f, phi = 2.f * kPi * uniform();
    const float r = std::sqrt(std::max(0.f, 1.f - y * y));
    const Vec2 st = latLongCoordinates(Vec3(r * std::cos(phi), y, r * std::sin(phi)), 30.f);
    if (st.y < halfRow || st.y > 1.f - halfRow) continue;
    const Color want = cache_->lookup(handle, st, previous);
    const Color got = map.bilinear(st);  // at the same (s, t) to the last bit
    for (int c = 0; c < 3; ++c) {
      float rel = std::abs(got[c] - want[c]) / (std::abs(want[c]) + 1e-3f);
      maxRelative = std::max(maxRelative, rel);
    }
    ++compared;
  }
  EXPECT_GT(compared, 19900);
  EXPECT_LT(maxRelative, 1e-5f) << "over " << compared << " directions";
}

TEST_F(EnvironmentTest, LatLongOverThePixelLimitIsAnInputErrorNamingTheFile) {
  EnvironmentDesc desc;
  desc.type = "latlong";
  desc.file = writeCoordinateMap();  // 64x32 = 2048 pixels
  desc.colorSpace = "raw";
  ASSERT_EQ(setenv("PASSFORGE_LIMIT_PIXELS", "2000", 1), 0);
  try {
    makeEnvironmentShader(desc, *color_, "", cache_.get());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("coords.exr"), std::string::npos) << what;
    EXPECT_NE(what.find("64x32"), std::string::npos) << what;
    EXPECT_NE(what.find("--limit pixels"), std::string::npos) << what;
  }
  unsetenv("PASSFORGE_LIMIT_PIXELS");
  // Decoded to float, 64 x 32 x 4 channels x 4 bytes = 32 KiB.
  ASSERT_EQ(setenv("PASSFORGE_LIMIT_IMAGE_MEMORY", "0.00002", 1), 0);
  try {
    makeEnvironmentShader(desc, *color_, "", cache_.get());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("coords.exr"), std::string::npos) << what;
    EXPECT_NE(what.find("image-memory"), std::string::npos) << what;
  }
  unsetenv("PASSFORGE_LIMIT_IMAGE_MEMORY");
  EXPECT_NO_THROW(makeEnvironmentShader(desc, *color_, "", cache_.get()));
}

TEST_F(EnvironmentTest, ShaderNodeSharesTheImplementation) {
  ShaderBuildContext build;
  build.textures = cache_.get();
  build.color = color_.get();
  const ShaderType& type = builtinShader("passforge_environment");
  std::string file = writeCoordinateMap();
  auto node = type.create(testing::makeInputs(type, {{"type", testing::text("latlong")},
                                                     {"file", testing::text(file)},
                                                     {"colorspace", testing::text("raw")},
                                                     {"rotation", testing::scalar(90.f)}}),
                          build);
  Color c = lookup(*node, Vec3(-1, 0, 0));
  EXPECT_NEAR(c.r, 0.5f, 2e-3f);
  EXPECT_NEAR(c.g, 0.5f, 2e-3f);
  // Node colors arrive in the working space already: no second conversion.
  auto constant =
      type.create(testing::makeInputs(type, {{"type", testing::text("constant")},
                                             {"color", testing::color(0.1f, 0.2f, 0.3f)},
                                             {"intensity", testing::scalar(10.f)}}),
                  build);
  Color k = lookup(*constant, Vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(k.r, 1.f);
  EXPECT_FLOAT_EQ(k.g, 2.f);
  EXPECT_FLOAT_EQ(k.b, 3.f);
  EXPECT_THROW(type.create(testing::makeInputs(type, {{"type", testing::text("sky")}}), build),
               InputError);
  EXPECT_THROW(type.create(testing::makeInputs(type, {{"type", testing::text("latlong")}}), build),
               InputError);
}

// The camera sees the scene environment in the background pass, oriented as documented.
TEST_F(EnvironmentTest, CameraBackgroundIsTheLatLongEnvironment) {
  setenv("XDG_CACHE_HOME", (dir_ / "xdg").c_str(), 1);
  std::string file = writeCoordinateMap();
  std::string text = R"({
    "options": {"width": 9, "height": 9, "samples": 1},
    "camera": {"eye": [0, 0, 0], "target": [1, 0, 0], "fov": 10},
    "environment": {"type": "latlong", "file": "coords.exr", "colorspace": "raw", "intensity": 1},
    "outputs": {"passes": ["beauty", "lighting"]}
  })";
  SceneDesc desc =
      parseSceneText(text, "env.json", dir_.string(), {}, builtinShaders(), builtinLights());
  RenderJobResult r =
      runRenderJob(desc, RenderJobOptions{std::nullopt, 1, false, false}, builtinShaders());
  const ImageLayer* background = nullptr;
  for (const ImageLayer& l : r.image.layers)
    if (l.name == "background") background = &l;
  ASSERT_NE(background, nullptr);
  // The center pixel looks along +X: s = 0.75, t = 0.5 (the camera jitter moves it
  // by less than a pixel of a 10 degree view, ~0.003 in s).
  size_t center = (4 * 9 + 4) * 3;
  EXPECT_NEAR(background->pixels[center + 0], 0.75f, 5e-3f);
  EXPECT_NEAR(background->pixels[center + 1], 0.5f, 5e-3f);
  EXPECT_NEAR(background->pixels[center + 2], 0.25f, 1e-4f);
}

}  // namespace
}  // namespace pf
