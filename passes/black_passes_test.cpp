// Which passes a still may leave out, and that only exactly-black ones go.
#include "passes/black_passes.h"
#include "io/image_types.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace pf {
namespace {

using ::testing::ElementsAre;

ImageLayer layer(const std::string& name, PassClass passClass, std::vector<float> pixels) {
  ImageLayer l;
  l.name = name;
  l.channels = {"R", "G", "B"};
  l.passClass = passClass;
  l.pixels = std::move(pixels);
  return l;
}

TEST(BlackPasses, OnlyLightingPassesRequestedThroughAGroupAreCandidates) {
  const PassLayout layout =
      PassLayout::resolve({{"beauty", "lighting", "ambient", "data"}, {}, {"key"}});
  const std::vector<std::string> candidates =
      passesDroppableWhenBlack(layout, {"beauty", "lighting", "ambient", "data"});
  EXPECT_EQ(std::count(candidates.begin(), candidates.end(), "ambient"), 0);  // named
  EXPECT_EQ(std::count(candidates.begin(), candidates.end(), "diffuse"), 1);
  EXPECT_EQ(std::count(candidates.begin(), candidates.end(), "beauty"), 0);
  EXPECT_EQ(std::count(candidates.begin(), candidates.end(), "depth"), 0);  // data stays
}

TEST(BlackPasses, ExactlyZeroEverywhereIsDroppedAnythingElseKept) {
  std::vector<ImageLayer> layers;
  layers.push_back(layer("beauty", PassClass::Beauty, {0, 0, 0}));
  layers.push_back(layer("ambient", PassClass::Lighting, {0, 0, 0, 0, 0, 0}));
  layers.push_back(layer("diffuse", PassClass::Lighting, {0, 0, 0, 0, 1e-30f, 0}));
  layers.push_back(layer("specular", PassClass::Lighting, {0, NAN, 0}));
  layers.push_back(layer("background", PassClass::Lighting, {-0.f, 0, 0}));
  layers.push_back(layer("emission", PassClass::Lighting, {0, 0, 0}));  // not a candidate
  const std::vector<std::string> dropped =
      dropBlackLayers(layers, {"ambient", "diffuse", "specular", "background"});
  EXPECT_THAT(dropped, ElementsAre("ambient", "background"));  // -0 is 0
  EXPECT_EQ(layers.front().name, "beauty");
  EXPECT_THAT(lightingLayerNames(layers), ElementsAre("diffuse", "specular", "emission"));
}

}  // namespace
}  // namespace pf
