// Tests of the strip writer: both paths, attributes and atomic commit.
#include "io/exr_strip_writer.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/exr_names.h"
#include "io/exr_reader.h"
#include "io/exr_test_support.h"

namespace pf {
namespace {

using exr_test::halfRounded;
using exr_test::TempDir;
namespace fs = std::filesystem;

ExrStripSpec smallSpec() {
  ExrStripSpec spec;
  spec.dataWindow = Box2i::fromOriginSize(1, 2, 5, 7);
  spec.displayWindow = Box2i::fromOriginSize(0, 0, 8, 10);
  spec.channelNames = {"R", "G", "B", "A"};
  spec.channelTypes = {PixelType::Half, PixelType::Half, PixelType::Half, PixelType::Float};
  spec.metadata.strings["passforge/comp/input"] = "in.exr";
  spec.metadata.ints["passforge/nonFinite"] = 4;
  spec.otherAttributes["screenWindowCenter"] = AttributeText{"float2", "0.5, 0.25"};
  return spec;
}

TEST(ExrStripWriter, WritesStripsWithTypesWindowsAndMetadata) {
  TempDir dir;
  const std::string path = dir.file("out.exr");
  ExrStripSpec spec = smallSpec();
  std::vector<float> pixels(5 * 7 * 4);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = 0.1f * float(i) + 0.013f;
  {
    ExrStripWriter writer(path, spec);
    writer.writeRows(0, 3, pixels.data());
    writer.writeRows(3, 7, pixels.data() + 3 * 5 * 4);
    EXPECT_FALSE(fs::exists(path));  // nothing visible before commit
    writer.commit();
  }
  auto file = ExrFile::open(path);
  const PartInfo& part = file->parts()[0];
  EXPECT_EQ(part.dataWindow.minX, 1);
  EXPECT_EQ(part.dataWindow.minY, 2);
  EXPECT_EQ(part.dataWindow.width(), 5);
  EXPECT_EQ(part.displayWindow.width(), 8);
  EXPECT_EQ(part.displayWindow.height(), 10);
  EXPECT_EQ(part.compression, "zip");
  EXPECT_EQ(part.metadata.strings.at("passforge/comp/input"), "in.exr");
  EXPECT_EQ(part.metadata.ints.at("passforge/nonFinite"), 4);
  EXPECT_EQ(part.otherAttributes.at("screenWindowCenter").value, "0.5, 0.25");
  const LayerInfo* beauty = file->findLayer("beauty");
  ASSERT_NE(beauty, nullptr);
  std::vector<const ChannelInfo*> channels;
  for (const char* name : {"R", "G", "B", "A"})
    for (const ChannelInfo& c : beauty->channels)
      if (c.shortName == name) channels.push_back(&c);
  ASSERT_EQ(channels.size(), 4u);
  EXPECT_EQ(channels[0]->type, PixelType::Half);
  EXPECT_EQ(channels[3]->type, PixelType::Float);
  std::vector<float> back;
  file->readChannels(channels, 0, 7, back);
  ASSERT_EQ(back.size(), pixels.size());
  for (size_t i = 0; i < pixels.size(); ++i)
    EXPECT_EQ(back[i], i % 4 == 3 ? pixels[i] : halfRounded(pixels[i])) << i;
}

TEST(ExrStripWriter, WritesChannelNamesUpToTheLongNameLimit) {
  // The names passforge checks up front (core/exr_names.h) are the ones the writer takes:
  // OpenEXRCore's default of 31 bytes refused a long light group after the render.
  TempDir dir;
  const std::string path = dir.file("long.exr");
  const std::string longest = std::string(kMaxExrNameBytes - 2, 'l') + ".R";
  ExrStripSpec spec = smallSpec();
  spec.channelNames = {longest};
  spec.channelTypes = {PixelType::Float};
  std::vector<float> pixels(5 * 7, 0.5f);
  {
    ExrStripWriter writer(path, spec);
    EXPECT_EQ(writer.fallbackReason(), "");  // OpenEXRCore's path, the one that refused
    writer.writeRows(0, 7, pixels.data());
    writer.commit();
  }
  auto file = ExrFile::open(path);
  const LayerInfo* layer = file->findLayer(longest.substr(0, longest.size() - 2));
  ASSERT_NE(layer, nullptr);
  EXPECT_EQ(layer->channels.at(0).shortName, "R");
  EXPECT_EQ(exrNameProblem(longest), "");
  EXPECT_NE(exrNameProblem(longest + "x"), "");
}

TEST(ExrStripWriter, SaysWhyAFileLeavesTheFastPath) {
  TempDir dir;
  ExrStripSpec spec = smallSpec();
  EXPECT_EQ(ExrStripWriter(dir.file("zip.exr"), spec).fallbackReason(), "");
  spec.compression = "piz";
  EXPECT_EQ(ExrStripWriter(dir.file("piz.exr"), spec).fallbackReason(), "compression piz");
  spec.compression = "zip";
  spec.otherAttributes["custom/ints"] = AttributeText{"int[3]", "1, 2, 3"};
  EXPECT_EQ(ExrStripWriter(dir.file("ints.exr"), spec).fallbackReason(),
            "attribute 'custom/ints' has no EXR type the fast path writes");
}

TEST(ExrStripWriter, UncommittedOrIncompleteLeavesNoFile) {
  TempDir dir;
  const std::string path = dir.file("out.exr");
  std::vector<float> row(5 * 4, 1.f);
  {
    ExrStripWriter writer(path, smallSpec());
    writer.writeRows(0, 1, row.data());
    EXPECT_THROW(writer.writeRows(2, 3, row.data()), RuntimeError);  // skipped row 1
    EXPECT_THROW(writer.commit(), RuntimeError);                     // rows missing
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir.path()));  // the temporary file is gone too
  EXPECT_THROW(ExrStripWriter(dir.file("missing/out.exr"), smallSpec()), RuntimeError);
  ExrStripSpec empty = smallSpec();
  empty.channelNames.clear();
  empty.channelTypes.clear();
  EXPECT_THROW(ExrStripWriter(path, empty), InputError);
}

}  // namespace
}  // namespace pf
