// Every examples/*.json, rendered small in-process: beauty is the sum of the
// lighting passes and the light groups sum to diffuse and specular, in the
// float layers the renderer hands to the EXR writer. (comp_identity_* checks
// the written file through `passforge comp`; this checks the render itself.)
//
// Tolerance 1e-5 relative: beauty is the float sum of the passes in registry
// order (exact), the groups are summed per light in a different order than
// the totals (float rounding).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "image/render_helpers.h"
#include "render/scene_builder.h"
#include "shaders/registry.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

namespace fs = std::filesystem;
using imagetest::nearRel;

std::vector<std::string> exampleScenes() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(PASSFORGE_SOURCE_DIR) / "examples"))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

class ExamplePasses : public ::testing::TestWithParam<std::string> {
 protected:
  // Textured examples cache their converted textures in a temp dir, not the user's cache.
  static void SetUpTestSuite() {
    cacheDir_ = std::make_unique<test::TempDir>("pf-examples-");
    ASSERT_EQ(setenv("XDG_CACHE_HOME", cacheDir_->path().c_str(), 1), 0);
  }
  static void TearDownTestSuite() {
    unsetenv("XDG_CACHE_HOME");
    cacheDir_.reset();
  }
  static inline std::unique_ptr<test::TempDir> cacheDir_;
};

TEST_P(ExamplePasses, BeautyIsTheSumOfTheLightingPassesAndGroupsSumToTheirTotals) {
  SceneDesc desc =
      loadSceneFile(GetParam(), {"options.width=64", "options.height=48", "options.samples=2"},
                    builtinShaders(), builtinLights());
  // Every lighting pass, and every light group the scene has.
  desc.outputs.passes = {"beauty", "lighting"};
  const std::vector<std::string> groups = lightGroupNames(desc);
  if (!groups.empty()) desc.outputs.passes.push_back("light_groups");
  auto r = imagetest::render(std::move(desc));

  std::vector<const ImageLayer*> lighting;
  for (const ImageLayer& l : r->result.image.layers)
    if (l.passClass == PassClass::Lighting) lighting.push_back(&l);
  ASSERT_EQ(lighting.size(), 8u);
  const ImageLayer& beauty = r->layer("beauty");
  const size_t pixels = beauty.pixels.size() / 4;
  float brightest = 0;
  for (size_t p = 0; p < pixels; ++p)
    for (size_t c = 0; c < 3; ++c) {
      double sum = 0;
      for (const ImageLayer* l : lighting) sum += l->pixels[p * 3 + c];
      const float b = beauty.pixels[p * 4 + c];
      ASSERT_TRUE(nearRel(b, sum, 1e-5, 1e-9)) << "pixel " << p << " channel " << c;
      brightest = std::max(brightest, b);
    }
  EXPECT_GT(brightest, 0.05f) << "the example renders (nearly) black";

  if (groups.empty()) return;
  for (const std::string total : {"diffuse", "specular"}) {
    const ImageLayer& t = r->layer(total);
    std::vector<double> sum(t.pixels.size(), 0.0);
    for (const std::string& g : groups) {
      const ImageLayer& part = r->layer(total + "_" + g);
      for (size_t i = 0; i < sum.size(); ++i) sum[i] += part.pixels[i];
    }
    for (size_t i = 0; i < sum.size(); ++i)
      ASSERT_TRUE(nearRel(t.pixels[i], sum[i], 1e-5, 1e-9)) << total << " value " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, ExamplePasses, ::testing::ValuesIn(exampleScenes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           // gtest names allow only letters, digits and '_'.
                           std::string name = fs::path(info.param).stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace pf
