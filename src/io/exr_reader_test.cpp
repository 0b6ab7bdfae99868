// Tests of ExrFile: layers across parts, classes, strips and read errors.
#include "io/exr_reader.h"

#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "core/error.h"
#include "io/exr_test_support.h"
#include "io/exr_writer.h"

namespace pf {
namespace {

using exr_test::halfRounded;
using exr_test::makeTestImage;
using exr_test::TempDir;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

namespace fs = std::filesystem;

std::vector<std::string> layerNames(const ExrFile& file) {
  std::vector<std::string> names;
  for (const LayerInfo& layer : file.layers()) names.push_back(layer.name);
  return names;
}

std::vector<std::string> shortNames(const LayerInfo& layer) {
  std::vector<std::string> names;
  for (const ChannelInfo& c : layer.channels) names.push_back(c.shortName);
  return names;
}

const ChannelInfo& channel(const ExrFile& file, const std::string& layer,
                           const std::string& shortName) {
  const LayerInfo* info = file.findLayer(layer);
  if (!info) throw std::runtime_error("no layer " + layer);
  for (const ChannelInfo& c : info->channels)
    if (c.shortName == shortName) return c;
  throw std::runtime_error("no channel " + layer + "." + shortName);
}

// The value the writer stored for (layer, channel) at data-window pixel (x, y).
float stored(const RenderImage& image, size_t layer, size_t c, int x, int y) {
  const ImageLayer& l = image.layers[layer];
  float v =
      l.pixels[(size_t(y) * size_t(image.dataWindow.width()) + size_t(x)) * l.channels.size() + c];
  return l.type == PixelType::Half && l.passClass != PassClass::Data ? halfRounded(v) : v;
}

void expectPassforgeLayout(const ExrFile& file) {
  EXPECT_THAT(layerNames(file), ElementsAre("beauty", "diffuse", "depth", "N", "instance_id"));
  const LayerInfo* beauty = file.findLayer("beauty");
  ASSERT_NE(beauty, nullptr);
  EXPECT_EQ(beauty->passClass, PassClass::Beauty);
  EXPECT_THAT(shortNames(*beauty), ElementsAre("R", "G", "B", "A"));
  EXPECT_EQ(beauty->channels[0].fullName, "R");
  EXPECT_EQ(beauty->channels[0].type, PixelType::Half);
  EXPECT_EQ(file.findLayer("diffuse")->passClass, PassClass::Lighting);
  EXPECT_EQ(file.findLayer("diffuse")->channels[2].fullName, "diffuse.B");
  EXPECT_EQ(file.findLayer("depth")->passClass, PassClass::Data);
  EXPECT_EQ(file.findLayer("depth")->channels[0].type, PixelType::Float);
  EXPECT_THAT(shortNames(*file.findLayer("N")), ElementsAre("X", "Y", "Z"));
  EXPECT_EQ(file.findLayer("instance_id")->channels[0].type, PixelType::Float);
  EXPECT_EQ(file.findLayer("nope"), nullptr);
}

void expectStripValues(const ExrFile& file, const RenderImage& image) {
  // Channels from several layers (and parts), in an order unlike the file's.
  std::vector<const ChannelInfo*> wanted = {&channel(file, "depth", "Z"),
                                            &channel(file, "beauty", "A"), &channel(file, "N", "Y"),
                                            &channel(file, "diffuse", "R")};
  std::vector<float> out;
  file.readChannels(wanted, 2, 5, out);
  ASSERT_EQ(out.size(), size_t(image.dataWindow.width()) * 3 * 4);
  for (int y = 2; y < 5; ++y)
    for (int x = 0; x < image.dataWindow.width(); ++x) {
      const float* px = &out[(size_t(y - 2) * size_t(image.dataWindow.width()) + size_t(x)) * 4];
      EXPECT_EQ(px[0], stored(image, 2, 0, x, y));
      EXPECT_EQ(px[1], stored(image, 0, 3, x, y));
      EXPECT_EQ(px[2], stored(image, 3, 1, x, y));
      EXPECT_EQ(px[3], stored(image, 1, 0, x, y));
    }
}

TEST(ExrReader, ReadsAPassforgeFile) {
  TempDir dir;
  const RenderImage image = makeTestImage();
  writeExr(dir.file("out.exr"), image, {"zips", false});
  auto file = ExrFile::open(dir.file("out.exr"));

  EXPECT_EQ(file->path(), dir.file("out.exr"));
  ASSERT_EQ(file->parts().size(), 1u);
  const PartInfo& part = file->parts()[0];
  EXPECT_EQ(part.name, "");
  EXPECT_EQ(part.compression, "zips");
  EXPECT_FALSE(part.tiled);
  EXPECT_EQ(part.dataWindow.minX, 3);
  EXPECT_EQ(part.dataWindow.minY, 2);
  EXPECT_EQ(part.dataWindow.width(), 10);
  EXPECT_EQ(part.dataWindow.height(), 7);
  EXPECT_EQ(part.displayWindow.minX, 0);
  EXPECT_EQ(part.displayWindow.width(), 16);
  EXPECT_EQ(part.displayWindow.height(), 12);
  EXPECT_EQ(part.metadata.strings.at("software"), "passforge test");
  EXPECT_EQ(part.metadata.strings.at("colorInteropID"), "lin_ap1_scene");
  EXPECT_EQ(part.metadata.ints.at("passforge/nonFinite"), 2);
  EXPECT_EQ(part.metadata.floats.at("passforge/exposure"), 1.5f);
  EXPECT_EQ(part.metadata.matrices.at("worldToCamera"),
            image.metadata.matrices.at("worldToCamera"));
  EXPECT_EQ(part.metadata.matrices.at("worldToNDC"), image.metadata.matrices.at("worldToNDC"));
  EXPECT_EQ(part.metadata.strings.count("compression"), 0u);  // in PartInfo::compression
  EXPECT_EQ(part.otherAttributes.at("screenWindowCenter").type, "float2");

  expectPassforgeLayout(*file);
  expectStripValues(*file, image);

  // A whole layer in file order (read straight into the output).
  std::vector<const ChannelInfo*> beauty;
  for (const ChannelInfo& c : file->findLayer("beauty")->channels) beauty.push_back(&c);
  std::vector<float> out;
  file->readChannels(beauty, 0, 7, out);
  ASSERT_EQ(out.size(), 10u * 7u * 4u);
  for (size_t i = 0; i < out.size(); ++i)
    ASSERT_EQ(out[i], halfRounded(image.layers[0].pixels[i])) << i;
}

TEST(ExrReader, MergesAMultipartFileIntoTheSameLayers) {
  TempDir dir;
  const RenderImage image = makeTestImage();
  writeExr(dir.file("out.exr"), image, {"zip", true});
  auto file = ExrFile::open(dir.file("out.exr"));

  ASSERT_EQ(file->parts().size(), 5u);
  EXPECT_EQ(file->parts()[0].name, "rgba");
  EXPECT_EQ(file->parts()[3].name, "N");
  EXPECT_EQ(file->parts()[3].metadata.strings.at("colorInteropID"), "data");
  EXPECT_EQ(channel(*file, "N", "Y").part, 3);
  EXPECT_EQ(channel(*file, "beauty", "A").part, 0);
  expectPassforgeLayout(*file);
  expectStripValues(*file, image);
}

TEST(ExrReader, ReadsTheDataPartOfALossyFile) {
  TempDir dir;
  const RenderImage image = makeTestImage();
  writeExr(dir.file("out.exr"), image, {"dwab", false});
  auto file = ExrFile::open(dir.file("out.exr"));
  ASSERT_EQ(file->parts().size(), 2u);
  EXPECT_EQ(file->parts()[1].name, "data");
  EXPECT_EQ(file->parts()[1].compression, "zip");
  EXPECT_EQ(channel(*file, "depth", "Z").part, 1);
  std::vector<float> out;
  file->readChannels({&channel(*file, "instance_id", "X")}, 0, 7, out);
  ASSERT_EQ(out.size(), 70u);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 10; ++x) EXPECT_EQ(out[size_t(y * 10 + x)], stored(image, 4, 0, x, y));
}

TEST(ExrReader, NotesWhereReadsLeaveTheFastPath) {
  TempDir dir;
  const RenderImage image = makeTestImage();
  writeExr(dir.file("lossy.exr"), image, {"dwab", false});
  auto file = ExrFile::open(dir.file("lossy.exr"));
  std::vector<float> out;
  file->readChannels({&channel(*file, "instance_id", "X")}, 0, 7, out);  // zip data part
  EXPECT_TRUE(file->fallbackNotes().empty());
  file->readChannels({&channel(*file, "beauty", "R")}, 0, 7, out);  // dwab part 0
  file->readChannels({&channel(*file, "beauty", "G")}, 0, 7, out);  // same note, once
  ASSERT_EQ(file->fallbackNotes(), std::vector<std::string>{
                                       "part 0: its compression is not none, zips or zip"});
  EXPECT_EQ(describeReadFallbacks(*file),
            std::vector<std::string>{"read '" + dir.file("lossy.exr") +
                                     "' through OpenImageIO, not the fast path: part 0: its "
                                     "compression is not none, zips or zip"});
}

// Writes one part per spec with OIIO; pixel value = channel + 0.001 * pixel index.
void writeWithOiio(const std::string& path, std::vector<OIIO::ImageSpec> specs) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  for (size_t p = 0; p < specs.size(); ++p) {
    bool ok = p == 0 ? out->open(path, int(specs.size()), specs.data())
                     : out->open(path, specs[p], OIIO::ImageOutput::AppendSubimage);
    ASSERT_TRUE(ok) << out->geterror();
    const OIIO::ImageSpec& spec = specs[p];
    std::vector<float> pixels(size_t(spec.image_pixels()) * size_t(spec.nchannels));
    for (size_t i = 0; i < pixels.size(); ++i)
      pixels[i] = float(i % size_t(spec.nchannels)) + 0.001f * float(i / size_t(spec.nchannels));
    ASSERT_TRUE(out->write_image(OIIO::TypeFloat, pixels.data())) << out->geterror();
  }
  ASSERT_TRUE(out->close()) << out->geterror();
}

OIIO::ImageSpec specWith(std::vector<std::string> channels, const std::string& partName = "") {
  OIIO::ImageSpec spec(8, 6, int(channels.size()), OIIO::TypeHalf);
  spec.channelnames = std::move(channels);
  if (!partName.empty()) spec.attribute("name", partName);
  return spec;
}

TEST(ExrReader, GroupsBlenderChannelsByTheLastDotAndGuessesClasses) {
  TempDir dir;
  const std::string path = dir.file("blender.exr");
  writeWithOiio(path, {specWith({"ViewLayer.Combined.R", "ViewLayer.Combined.G",
                                 "ViewLayer.Combined.B", "ViewLayer.Combined.A",
                                 "ViewLayer.Depth.Z", "ViewLayer.Normal.X", "ViewLayer.Normal.Y",
                                 "ViewLayer.Normal.Z", "ViewLayer.DiffDir.R", "ViewLayer.DiffDir.G",
                                 "ViewLayer.DiffDir.B", "ViewLayer.IndexOB.X", "ViewLayer.AO.R"})});
  auto file = ExrFile::open(path);
  ASSERT_NE(file->findLayer("ViewLayer.Combined"), nullptr);
  EXPECT_THAT(shortNames(*file->findLayer("ViewLayer.Combined")), ElementsAre("R", "G", "B", "A"));
  EXPECT_EQ(file->findLayer("ViewLayer.Combined")->channels[0].fullName, "ViewLayer.Combined.R");
  EXPECT_EQ(file->findLayer("ViewLayer.Combined")->passClass, PassClass::Beauty);
  EXPECT_EQ(file->findLayer("ViewLayer.Depth")->passClass, PassClass::Data);
  EXPECT_EQ(file->findLayer("ViewLayer.Normal")->passClass, PassClass::Data);
  EXPECT_EQ(file->findLayer("ViewLayer.IndexOB")->passClass, PassClass::Data);
  EXPECT_EQ(file->findLayer("ViewLayer.AO")->passClass, PassClass::Utility);
  EXPECT_EQ(file->findLayer("ViewLayer.DiffDir")->passClass, PassClass::Lighting);
  EXPECT_EQ(file->findLayer("ViewLayer.DiffDir")->channels[1].type, PixelType::Half);
  EXPECT_EQ(file->findLayer("beauty"), nullptr);
  EXPECT_EQ(file->layers().size(), 6u);

  std::vector<float> out;
  const ChannelInfo& depth = channel(*file, "ViewLayer.Depth", "Z");
  file->readChannels({&depth}, 1, 2, out);
  ASSERT_EQ(out.size(), 8u);
  for (int x = 0; x < 8; ++x)  // depth was written as channel 4
    EXPECT_EQ(out[size_t(x)], halfRounded(4.f + 0.001f * float(1 * 8 + x))) << "pixel " << x;
}

TEST(ExrReader, NamesBareChannelsOfLaterPartsAfterThePartAndMergesSameNamedLayers) {
  TempDir dir;
  const std::string path = dir.file("parts.exr");
  writeWithOiio(path,
                {specWith({"R", "G", "B", "A", "depth.Z"}, "rgba"),
                 specWith({"R", "G", "B"}, "diffuse"), specWith({"depth.W", "N.X"}, "extra")});
  auto file = ExrFile::open(path);
  EXPECT_THAT(layerNames(*file), ElementsAre("beauty", "depth", "diffuse", "N"));
  EXPECT_EQ(file->findLayer("beauty")->passClass, PassClass::Beauty);
  EXPECT_EQ(file->findLayer("diffuse")->passClass, PassClass::Lighting);
  EXPECT_EQ(channel(*file, "diffuse", "R").part, 1);
  EXPECT_EQ(channel(*file, "diffuse", "R").fullName, "R");
  const LayerInfo* depth = file->findLayer("depth");
  ASSERT_EQ(depth->channels.size(), 2u);
  EXPECT_EQ(depth->channels[0].part, 0);
  EXPECT_EQ(depth->channels[1].part, 2);
  EXPECT_EQ(depth->channels[1].shortName, "W");

  std::vector<float> out;
  file->readChannels({&depth->channels[1], &channel(*file, "diffuse", "B"), &depth->channels[0]}, 5,
                     6, out);
  ASSERT_EQ(out.size(), 24u);
  for (int x = 0; x < 8; ++x) {
    const float pixel = float(5 * 8 + x);
    EXPECT_EQ(out[size_t(x) * 3 + 0], halfRounded(0.f + 0.001f * pixel));
    EXPECT_EQ(out[size_t(x) * 3 + 1], halfRounded(2.f + 0.001f * pixel));
    EXPECT_EQ(out[size_t(x) * 3 + 2], halfRounded(4.f + 0.001f * pixel));
  }
}

TEST(ExrReader, ReadsStripsOfATiledFile) {
  TempDir dir;
  const std::string path = dir.file("tiled.exr");
  OIIO::ImageSpec spec(40, 37, 4, OIIO::TypeFloat);
  spec.channelnames = {"R", "G", "B", "uv.U"};
  spec.x = 5;
  spec.y = 3;
  spec.tile_width = 16;
  spec.tile_height = 16;
  writeWithOiio(path, {spec});

  auto file = ExrFile::open(path);
  ASSERT_EQ(file->parts().size(), 1u);
  EXPECT_TRUE(file->parts()[0].tiled);
  std::vector<float> out;
  file->readChannels({&channel(*file, "uv", "U"), &channel(*file, "beauty", "G")}, 13, 35, out);
  ASSERT_EQ(out.size(), size_t(40 * 22 * 2));
  for (int y = 13; y < 35; ++y)
    for (int x = 0; x < 40; ++x) {
      const size_t i = size_t((y - 13) * 40 + x) * 2;
      const float pixel = float(y * 40 + x);
      ASSERT_EQ(out[i], 3.f + 0.001f * pixel) << x << "," << y;
      ASSERT_EQ(out[i + 1], 1.f + 0.001f * pixel) << x << "," << y;
    }
}

TEST(ExrReader, ConcurrentReadsReturnTheSameAsSequentialOnes) {
  TempDir dir;
  const RenderImage image = makeTestImage();
  writeExr(dir.file("out.exr"), image, {"zip", true});
  auto file = ExrFile::open(dir.file("out.exr"));
  std::vector<const ChannelInfo*> wanted = {
      &channel(*file, "beauty", "R"), &channel(*file, "depth", "Z"), &channel(*file, "N", "X")};
  std::vector<std::vector<float>> sequential(7), concurrent(7);
  for (int y = 0; y < 7; ++y) file->readChannels(wanted, y, y + 1, sequential[size_t(y)]);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < 20; ++round)
        for (int y = t; y < 7; y += 4) file->readChannels(wanted, y, y + 1, concurrent[size_t(y)]);
    });
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(concurrent, sequential);
  EXPECT_EQ(sequential[3][0], stored(image, 0, 0, 0, 3));
}

TEST(ExrReader, RejectsRowsOutsideTheDataWindow) {
  TempDir dir;
  writeExr(dir.file("out.exr"), makeTestImage(), {});
  auto file = ExrFile::open(dir.file("out.exr"));
  std::vector<float> out;
  EXPECT_THROW(file->readChannels({&channel(*file, "depth", "Z")}, 5, 8, out), RuntimeError);
  EXPECT_THROW(file->readChannels({&channel(*file, "depth", "Z")}, -1, 2, out), RuntimeError);
  ChannelInfo bogus = channel(*file, "depth", "Z");
  bogus.indexInPart = 99;
  EXPECT_THROW(file->readChannels({&bogus}, 0, 1, out), RuntimeError);
}

// Runs open + a full read; returns the RuntimeError message ("" when nothing threw).
std::string openAndReadError(const std::string& path) {
  try {
    auto file = ExrFile::open(path);
    std::vector<const ChannelInfo*> all;
    for (const LayerInfo& layer : file->layers())
      for (const ChannelInfo& c : layer.channels) all.push_back(&c);
    std::vector<float> out;
    file->readChannels(all, 0, file->parts()[0].dataWindow.height(), out);
  } catch (const RuntimeError& e) {
    return e.what();
  }
  return "";
}

TEST(ExrReader, TruncatedFileFailsNamingTheFile) {
  TempDir dir;
  const std::string path = dir.file("truncated.exr");
  OIIO::ImageSpec spec(256, 256, 4, OIIO::TypeFloat);
  spec.attribute("compression", "zip");
  writeWithOiio(path, {spec});
  ASSERT_EQ(openAndReadError(path), "");
  fs::resize_file(path, fs::file_size(path) / 2);
  EXPECT_THAT(openAndReadError(path), HasSubstr(path));
}

TEST(ExrReader, NonExrAndMissingFilesFailNamingTheFile) {
  TempDir dir;
  const std::string text = dir.file("notes.exr");
  std::ofstream(text) << "this is not an OpenEXR file";
  EXPECT_THAT(openAndReadError(text), HasSubstr(text));
  const std::string missing = dir.file("missing.exr");
  EXPECT_THAT(openAndReadError(missing), HasSubstr(missing));
  EXPECT_THAT(openAndReadError(dir.path().string()), HasSubstr(dir.path().string()));
}

}  // namespace
}  // namespace pf
