// guessPassClass and layerContent: the layer names of passforge, Blender, Nuke and Arnold.
#include "io/layer_class.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

TEST(LayerClass, GuessesTheClassFromTheLastNameComponent) {
  EXPECT_EQ(guessPassClass("ViewLayer.Combined"), PassClass::Beauty);
  EXPECT_EQ(guessPassClass("rgba"), PassClass::Beauty);
  EXPECT_EQ(guessPassClass("ViewLayer.AO"), PassClass::Utility);
  EXPECT_EQ(guessPassClass("bent_normal"), PassClass::Utility);
  EXPECT_EQ(guessPassClass("ViewLayer.Depth"), PassClass::Data);
  EXPECT_EQ(guessPassClass("CryptoObject00"), PassClass::Data);
  EXPECT_EQ(guessPassClass("ObjectID"), PassClass::Data);
  EXPECT_EQ(guessPassClass("ViewLayer.IndexOB"), PassClass::Data);
  EXPECT_EQ(guessPassClass("instance_id"), PassClass::Data);
  EXPECT_EQ(guessPassClass("N"), PassClass::Data);
  EXPECT_EQ(guessPassClass("ViewLayer.DiffDir"), PassClass::Lighting);
  EXPECT_EQ(guessPassClass("fluid"), PassClass::Lighting);  // "id" is a word, not a suffix
}

TEST(LayerClass, ColorAndUtilityFollowTheClass) {
  EXPECT_EQ(layerContent("beauty", PassClass::Beauty, {"R", "G", "B", "A"}), LayerContent::Color);
  EXPECT_EQ(layerContent("diffuse", PassClass::Lighting, {"R", "G", "B"}), LayerContent::Color);
  EXPECT_EQ(layerContent("diffuse_key", PassClass::LightGroup, {"R", "G", "B"}),
            LayerContent::Color);
  EXPECT_EQ(layerContent("occlusion", PassClass::Utility, {"R", "G", "B", "A"}),
            LayerContent::Utility);
  // The class decides first: a lighting layer with a lone "id" channel is still colour.
  EXPECT_EQ(layerContent("grid", PassClass::Lighting, {"id"}), LayerContent::Color);
}

TEST(LayerClass, DataLayersAreIdsNormalsUvOrOtherData) {
  EXPECT_EQ(layerContent("instance_id", PassClass::Data, {"id"}), LayerContent::Id);
  EXPECT_EQ(layerContent("CryptoObject00", PassClass::Data, {"R", "G", "B", "A"}),
            LayerContent::Cryptomatte);
  EXPECT_EQ(layerContent("ViewLayer.CryptoMaterial12", PassClass::Data, {"R", "G", "B", "A"}),
            LayerContent::Cryptomatte);
  // The preview layer (no rank digits) and odd channel sets are not rank layers.
  EXPECT_NE(layerContent("CryptoObject", PassClass::Data, {"R", "G", "B"}),
            LayerContent::Cryptomatte);
  EXPECT_NE(layerContent("CryptoObject00", PassClass::Data, {"X"}), LayerContent::Cryptomatte);
  EXPECT_EQ(layerContent("material_id", PassClass::Data, {"id"}), LayerContent::Id);
  EXPECT_EQ(layerContent("ObjectID", PassClass::Data, {"X"}), LayerContent::Id);
  EXPECT_EQ(layerContent("ViewLayer.IndexOB", PassClass::Data, {"X"}), LayerContent::Id);
  EXPECT_EQ(layerContent("mask", PassClass::Data, {"id"}), LayerContent::Id);  // lone id channel
  EXPECT_EQ(layerContent("N", PassClass::Data, {"X", "Y", "Z"}), LayerContent::Normal);
  EXPECT_EQ(layerContent("ViewLayer.Normal", PassClass::Data, {"X", "Y", "Z"}),
            LayerContent::Normal);
  EXPECT_EQ(layerContent("uv", PassClass::Data, {"U", "V"}), LayerContent::Uv);
  EXPECT_EQ(layerContent("depth", PassClass::Data, {"Z"}), LayerContent::OtherData);
  EXPECT_EQ(layerContent("P", PassClass::Data, {"X", "Y", "Z"}), LayerContent::OtherData);
  EXPECT_EQ(layerContent("fluid", PassClass::Data, {"R"}), LayerContent::OtherData);
}

}  // namespace
}  // namespace pf
