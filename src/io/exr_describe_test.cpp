// Tests of `passforge info`'s EXR description.
#include "io/exr_describe.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/exr_test_support.h"
#include "io/exr_writer.h"

namespace pf {
namespace {

using exr_test::makeTestImage;
using exr_test::TempDir;
using nlohmann::json;
using ::testing::HasSubstr;

json describeWritten(const TempDir& dir, const ExrWriteOptions& options) {
  writeExr(dir.file("out.exr"), makeTestImage(), options);
  return describeExr(*ExrFile::open(dir.file("out.exr")));
}

TEST(ExrDescribe, JsonHasTheDocumentedTopLevelKeysAndParts) {
  TempDir dir;
  json d = describeWritten(dir, {"dwab", false});
  EXPECT_EQ(d.size(), 3u);
  EXPECT_EQ(d.at("file"), dir.file("out.exr"));
  ASSERT_EQ(d.at("parts").size(), 2u);

  const json& rgba = d["parts"][0];
  EXPECT_EQ(rgba.at("index"), 0);
  EXPECT_EQ(rgba.at("name"), "rgba");
  EXPECT_EQ(rgba.at("compression"), "dwab");
  EXPECT_EQ(rgba.at("tiled"), false);
  EXPECT_EQ(rgba.at("dataWindow"), json({{"x", 3}, {"y", 2}, {"width", 10}, {"height", 7}}));
  EXPECT_EQ(rgba.at("displayWindow"), json({{"x", 0}, {"y", 0}, {"width", 16}, {"height", 12}}));
  EXPECT_EQ(rgba.at("channels"), json({"R", "G", "B", "A", "diffuse.R", "diffuse.G", "diffuse.B"}));
  EXPECT_EQ(d["parts"][1].at("name"), "data");
  EXPECT_EQ(d["parts"][1].at("compression"), "zip");
}

TEST(ExrDescribe, JsonListsLayersWithClassesAndChannelTypes) {
  TempDir dir;
  json d = describeWritten(dir, {"dwab", false});
  const json& layers = d.at("layers");
  ASSERT_EQ(layers.size(), 5u);
  EXPECT_EQ(layers[0].at("name"), "beauty");
  EXPECT_EQ(layers[0].at("class"), "beauty");
  EXPECT_EQ(layers[0].at("channels")[3],
            json({{"name", "A"}, {"fullName", "A"}, {"type", "half"}, {"part", 0}}));
  EXPECT_EQ(layers[2].at("name"), "depth");
  EXPECT_EQ(layers[2].at("class"), "data");
  EXPECT_EQ(layers[2].at("channels")[0],
            json({{"name", "Z"}, {"fullName", "depth.Z"}, {"type", "float"}, {"part", 1}}));
}

TEST(ExrDescribe, JsonMetadataIsTypedWithMatricesAsSixteenNumbers) {
  TempDir dir;
  json d = describeWritten(dir, {});
  const json& meta = d["parts"][0].at("metadata");
  EXPECT_EQ(meta.at("software"), json({{"type", "string"}, {"value", "passforge test"}}));
  EXPECT_EQ(meta.at("passforge/nonFinite"), json({{"type", "int"}, {"value", 2}}));
  EXPECT_EQ(meta.at("passforge/exposure"), json({{"type", "float"}, {"value", 1.5}}));
  const json& m = meta.at("worldToCamera");
  EXPECT_EQ(m.at("type"), "m44f");
  ASSERT_EQ(m.at("value").size(), 16u);
  EXPECT_EQ(m["value"][0], 1.0);
  EXPECT_EQ(m["value"][5], 2.25);  // row 1, column 1: 1 + 5 * 0.25
  EXPECT_EQ(m["value"][15], 4.75);
  EXPECT_EQ(meta.at("screenWindowCenter").at("type"), "float2");
  EXPECT_TRUE(json::parse(meta.at("passforge/passes").at("value").get<std::string>()).is_array());
  EXPECT_FALSE(meta.contains("compression"));
}

TEST(ExrDescribe, JsonFloatsUseTheShortestExactDecimal) {
  TempDir dir;
  RenderImage image = makeTestImage();
  image.metadata.floats["passforge/gain"] = 0.1f;
  writeExr(dir.file("out.exr"), image, {});
  json d = describeExr(*ExrFile::open(dir.file("out.exr")));
  EXPECT_EQ(d["parts"][0]["metadata"]["passforge/gain"]["value"].dump(), "0.1");
}

TEST(ExrDescribe, TextIsGroupedByPartLayerAndMetadata) {
  TempDir dir;
  std::string text = formatExrDescription(describeWritten(dir, {"dwab", false}));
  EXPECT_THAT(text, HasSubstr("parts: 2\n"));
  EXPECT_THAT(text, HasSubstr("part 0 \"rgba\": dwab, scanline, data window (3,2) 10x7, "
                              "display window (0,0) 16x12, 7 channels"));
  EXPECT_THAT(text, HasSubstr("layers: 5\n"));
  EXPECT_THAT(text, ::testing::ContainsRegex("beauty +beauty +0 +R G B A \\(half\\)"));
  EXPECT_THAT(text, ::testing::ContainsRegex("N +data +1 +X Y Z \\(float\\)"));
  EXPECT_THAT(text, ::testing::ContainsRegex(
                        "worldToCamera +m44f +1 1.25 1.5 1.75 2 2.25 2.5 2.75 3 3.25 3.5 3.75 4 "
                        "4.25 4.5 4.75\n"));
  // The data part repeats only what differs from part 0.
  const std::string dataPart = text.substr(text.find("metadata of part 1"));
  EXPECT_THAT(dataPart, ::testing::ContainsRegex("colorInteropID +string +data"));
  EXPECT_THAT(dataPart, ::testing::Not(HasSubstr("worldToCamera")));
}

}  // namespace
}  // namespace pf
