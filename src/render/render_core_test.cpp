// The render core: determinism across threads, tile order and regions; the
// film's beauty sum; NaN sanitizing; data passes.
#include <gtest/gtest.h>

#include <cstring>

#include "passes/pass_layout.h"
#include "passes/pass_registry.h"
#include "render/render_job.h"
#include "render/scene_builder.h"
#include "shaders/registry.h"
#include "support/test_shaders.h"

namespace pf {
namespace {

RenderJobResult render(const SceneDesc& d, RenderJobOptions o) {
  BuiltScene built = buildScene(d, testing::testShaders());
  return renderBuiltScene(d, built, o);
}

const ImageLayer& layer(const RenderImage& img, const std::string& name) {
  for (const ImageLayer& l : img.layers)
    if (l.name == name) return l;
  throw std::runtime_error("no layer " + name);
}

bool bitIdentical(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(RenderCore, BitIdenticalForAnyThreadCountAndTileOrder) {
  SceneDesc d = testing::cornellTestScene(48, 36, 4);
  RenderJobResult one = render(d, RenderJobOptions{std::nullopt, 1, false, false});
  RenderJobResult two = render(d, RenderJobOptions{std::nullopt, 2, false, false});
  RenderJobResult reversed = render(d, RenderJobOptions{std::nullopt, 2, true, false});
  ASSERT_EQ(one.image.layers.size(), two.image.layers.size());
  for (size_t i = 0; i < one.image.layers.size(); ++i) {
    EXPECT_TRUE(bitIdentical(one.image.layers[i].pixels, two.image.layers[i].pixels))
        << one.image.layers[i].name;
    EXPECT_TRUE(bitIdentical(one.image.layers[i].pixels, reversed.image.layers[i].pixels))
        << one.image.layers[i].name;
  }
  // The image is not trivially empty: the box and the ball were hit.
  const ImageLayer& beauty = layer(one.image, "beauty");
  float maxValue = *std::max_element(beauty.pixels.begin(), beauty.pixels.end());
  EXPECT_GT(maxValue, 0.3f);
}

// Camera rays are traced in packets of whole pixels (5 pixels at 2 samples + a data ray):
// the region's edges cut packets, which must not change a pixel. 20 samples take the
// pixel-by-pixel path.
class RegionSamples : public ::testing::TestWithParam<int> {};

TEST_P(RegionSamples, RegionEqualsTheSamePixelsOfTheFullFrame) {
  SceneDesc d = testing::cornellTestScene(40, 30, GetParam());
  RenderJobResult full = render(d, RenderJobOptions{std::nullopt, 2, false, false});
  Region r{13, 7, 31, 22};  // not aligned to the 8-pixel tiles, nor to the packets
  RenderJobResult part = render(d, RenderJobOptions{r, 2, false, false});
  EXPECT_EQ(part.image.dataWindow.minX, 13);
  EXPECT_EQ(part.image.dataWindow.minY, 7);
  EXPECT_EQ(part.image.dataWindow.width(), 18);
  EXPECT_EQ(part.image.dataWindow.height(), 15);
  EXPECT_EQ(part.image.displayWindow.width(), 40);
  for (size_t li = 0; li < full.image.layers.size(); ++li) {
    const ImageLayer& f = full.image.layers[li];
    const ImageLayer& p = part.image.layers[li];
    size_t nc = f.channels.size();
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x)
        for (size_t c = 0; c < nc; ++c) {
          float a = f.pixels[(static_cast<size_t>(y) * 40 + x) * nc + c];
          float b = p.pixels[(static_cast<size_t>(y - r.y0) * r.width() + (x - r.x0)) * nc + c];
          ASSERT_EQ(std::memcmp(&a, &b, sizeof(float)), 0) << f.name << " at " << x << "," << y;
        }
  }
}

INSTANTIATE_TEST_SUITE_P(RenderCore, RegionSamples, ::testing::Values(2, 20));

TEST(RenderCore, BeautyIsExactlyTheFloatSumOfLightingPasses) {
  SceneDesc d = testing::cornellTestScene(24, 18, 3);
  RenderJobResult r = render(d, RenderJobOptions{std::nullopt, 2, false, false});
  const ImageLayer& beauty = layer(r.image, "beauty");
  std::vector<const ImageLayer*> lighting;
  for (const ImageLayer& l : r.image.layers)
    if (l.passClass == PassClass::Lighting) lighting.push_back(&l);
  ASSERT_EQ(lighting.size(), lightingPassNamesInSumOrder().size());  // every lighting pass
  size_t pixels = beauty.pixels.size() / 4;
  for (size_t p = 0; p < pixels; ++p)
    for (int c = 0; c < 3; ++c) {
      float sum = lighting[0]->pixels[p * 3 + c];
      for (size_t i = 1; i < lighting.size(); ++i) sum += lighting[i]->pixels[p * 3 + c];
      ASSERT_EQ(sum, beauty.pixels[p * 4 + c]) << "pixel " << p;
    }
}

TEST(RenderCore, NonFiniteValuesAreCountedAndReplaced) {
  SceneDesc d = testing::cornellTestScene(16, 12, 2);
  d.shaders.push_back(ShaderDesc{"nan", "test_nan", {}, {}});
  d.materials[0].surface = "nan";
  RenderJobResult r = render(d, RenderJobOptions{std::nullopt, 1, false, false});
  EXPECT_GT(r.stats.nonFiniteSamples, 0u);
  EXPECT_EQ(r.image.metadata.ints.at("passforge/nonFinite"),
            static_cast<int>(r.stats.nonFiniteSamples));
  for (const ImageLayer& l : r.image.layers)
    for (float v : l.pixels) ASSERT_TRUE(std::isfinite(v)) << l.name;
  // The NaN shader is not decomposed: its finite channels land in emission.
  const ImageLayer& emission = layer(r.image, "emission");
  float maxGreen = 0.f;
  for (size_t p = 0; p < emission.pixels.size() / 3; ++p)
    maxGreen = std::max(maxGreen, emission.pixels[p * 3 + 1]);
  EXPECT_FLOAT_EQ(maxGreen, 0.5f);
}

TEST(RenderCore, DataPassesAtPixelCenters) {
  SceneDesc d = testing::cornellTestScene(32, 32, 1);
  RenderJobResult r = render(d, RenderJobOptions{std::nullopt, 1, false, false});
  const ImageLayer& depth = layer(r.image, "depth");
  const ImageLayer& pos = layer(r.image, "P");
  const ImageLayer& inst = layer(r.image, "instance_id");
  const ImageLayer& n = layer(r.image, "N");
  // Pixel (16, 7) looks just over the tall box at the back wall (z = -1.04
  // at x = 0): depth = 3.4 - z along the view axis.
  size_t center = 7 * 32 + 16;
  float z = pos.pixels[center * 3 + 2];
  EXPECT_NEAR(depth.pixels[center], 3.4f - z, 1e-4f);
  EXPECT_NEAR(z, -1.04f, 0.02f);
  EXPECT_EQ(inst.pixels[center], 1.f);                // the box is instance 0 -> id 1
  EXPECT_NEAR(n.pixels[center * 3 + 2], 1.f, 1e-3f);  // back wall faces the camera
  // ids are integers everywhere
  for (float v : inst.pixels) EXPECT_EQ(v, std::floor(v));
  // uv.A is the pixel-center hit: 1 wherever an instance was hit, 0 where none.
  const ImageLayer& uv = layer(r.image, "uv");
  ASSERT_EQ(uv.channels, (std::vector<std::string>{"U", "V", "A"}));
  int covered = 0;
  for (size_t p = 0; p < inst.pixels.size(); ++p) {
    EXPECT_EQ(uv.pixels[p * 3 + 2], inst.pixels[p] > 0.f ? 1.f : 0.f) << p;
    covered += uv.pixels[p * 3 + 2] > 0.f;
  }
  EXPECT_GT(covered, 0);
}

TEST(RenderCore, RayStatisticsCountOneRenderAtATime) {
  SceneDesc d = testing::cornellTestScene(16, 12, 2);
  BuiltScene built = buildScene(d, testing::testShaders());
  RenderJobResult first = renderBuiltScene(d, built, RenderJobOptions{});
  RenderJobResult second = renderBuiltScene(d, built, RenderJobOptions{});
  // 2 camera samples + 1 data ray per pixel, each render on its own.
  EXPECT_EQ(first.stats.rays[static_cast<size_t>(RayKind::Camera)], 16u * 12u * 2u);
  EXPECT_EQ(first.stats.rays[static_cast<size_t>(RayKind::Data)], 16u * 12u);
  EXPECT_EQ(first.stats.rays, second.stats.rays);
}

TEST(RenderCore, RegionOutsideTheFrameIsAnInputError) {
  SceneDesc d = testing::cornellTestScene(16, 16, 1);
  EXPECT_THROW(render(d, RenderJobOptions{Region{0, 0, 17, 8}, 1, false, false}), InputError);
  EXPECT_THROW(render(d, RenderJobOptions{Region{5, 5, 5, 8}, 1, false, false}), InputError);
}

TEST(PassLayout, GroupsExpandAndUnknownPassesAreErrors) {
  PassLayout l = PassLayout::resolve({{"beauty", "data"}, {}, {}});
  ASSERT_EQ(l.passes().size(), 7u);
  EXPECT_EQ(l.passes()[0].name, "beauty");
  EXPECT_TRUE(l.needsDataRay());
  PassLayout g = PassLayout::resolve({{"light_groups", "diffuse"}, {}, {"key", "fill"}});
  std::vector<std::string> names;
  for (const PassDef& p : g.passes()) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"diffuse", "diffuse_key", "specular_key",
                                             "diffuse_fill", "specular_fill"}));
  try {
    PassLayout::resolve({{"beauty", "difuse"}, {}, {}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown pass 'difuse'"), std::string::npos);
  }
  EXPECT_THROW(PassLayout::resolve({{"depth"}, {{"depth", PixelType::Half}}, {}}), InputError);
}

TEST(PassLayout, CryptomattePassesExpandToRankLayersOfTwoRanks) {
  PassLayout six = PassLayout::resolve({{"beauty", "crypto_object", "crypto_asset"}, {}, {}});
  std::vector<std::string> names;
  for (const PassDef& p : six.passes()) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"beauty", "CryptoObject00", "CryptoObject01",
                                             "CryptoObject02", "CryptoAsset00", "CryptoAsset01",
                                             "CryptoAsset02"}));
  EXPECT_TRUE(six.needsCrypto());
  EXPECT_FALSE(six.needsDataRay());  // coverage comes from the camera samples
  EXPECT_EQ(six.cryptoKinds(), (std::vector<CryptoKind>{CryptoKind::Object, CryptoKind::Asset}));
  EXPECT_EQ(six.passes()[2].cryptoLayer, 1);
  EXPECT_EQ(six.passes()[2].passClass, PassClass::Data);
  EXPECT_EQ(PassLayout::resolve({{"crypto_material"}, {}, {}, 5}).passes().size(), 3u);
  EXPECT_EQ(PassLayout::resolve({{"crypto_material"}, {}, {}, 2}).passes().size(), 1u);
  EXPECT_THROW(PassLayout::resolve({{"crypto_material"}, {}, {}, 0}), InputError);
  EXPECT_THROW(
      PassLayout::resolve({{"crypto_material"}, {{"crypto_material", PixelType::Half}}, {}}),
      InputError);
  // Not in the data group: it would change every file that asks for "data".
  EXPECT_FALSE(PassLayout::resolve({{"data"}, {}, {}}).needsCrypto());
}

TEST(GeneratedMaterials, PhongLiteralsMustNameDeclaredParameters) {
  // The builder fills generated mib_illum_phong nodes (OBJ materials, the
  // default material) by parameter name; building them must not throw.
  SceneDesc d = testing::cornellTestScene(8, 6, 1);
  d.instances[1].material.clear();  // the ball gets the default material
  EXPECT_NO_THROW(buildScene(d, testing::testShaders()));

  const std::vector<ParamDecl>& phong = builtinShader("mib_illum_phong").params;
  std::vector<Input> in = literalInputs(phong, {{"exponent", ParamValue::ofScalar(3.f)}});
  ASSERT_EQ(in.size(), phong.size());
  for (size_t i = 0; i < phong.size(); ++i) {
    EXPECT_FALSE(in[i].isSet);
    if (phong[i].name == "exponent")
      EXPECT_EQ(in[i].value.scalar, 3.f);
    else
      EXPECT_EQ(in[i].value.describe(), phong[i].defaultValue.describe()) << phong[i].name;
  }
  // A renamed or retyped parameter is an error, not a value silently left at its default.
  EXPECT_THROW(literalInputs(phong, {{"specular_exponent", ParamValue::ofScalar(3.f)}}),
               std::logic_error);
  EXPECT_THROW(literalInputs(phong, {{"exponent", ParamValue::ofInteger(3)}}), std::logic_error);
}

}  // namespace
}  // namespace pf

namespace pf {
namespace {

// Tiles rendered on different hosts and builds merge only if every sample pattern is keyed
// by the same values: a fixed hash of shader node names and a fixed sampler. A change of
// pattern (a new hash, a new scramble) shows here first.
TEST(SamplePatterns, NodeIdsAndSampleValuesArePinned) {
  EXPECT_EQ(shaderNodeIdOf("floor"), 17439032921528767322ull);
  EXPECT_EQ(shaderNodeIdOf("passforge_default"), 5037436390917734306ull);
  const SampleKey key =
      SampleKey::forPixel(3, 5).with(shaderNodeIdOf("floor")).with(SamplePurpose::Glossy);
  const Vec2 a = sample2D(key, 0), b = sample2D(key, 7);
  EXPECT_EQ(a.x, 0x1.02e9aap-2f);
  EXPECT_EQ(a.y, 0x1.b5923ep-3f);
  EXPECT_EQ(b.x, 0x1.d7a0ecp-1f);
  EXPECT_EQ(b.y, 0x1.2645c4p-1f);
  EXPECT_EQ(sample1D(SampleKey::forPixel(0, 0).with(SamplePurpose::ShutterTime), 3),
            0x1.e86e2ep-2f);
}

}  // namespace
}  // namespace pf
