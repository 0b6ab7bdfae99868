// ExrFile (the OpenEXRCore + libdeflate fast path, with OpenImageIO behind it) against
// OpenImageIO's own reader, on files OpenImageIO writes in every layout passforge reads:
// every compression, scanline, tiled and mip-mapped, single- and multi-part, parts with
// different data windows, negative data-window origins, half and float channels. Every
// value read must be bit-identical, whole and in strips.
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "io/exr_core/fast_path.h"
#include "io/exr_reader.h"
#include "io/exr_test_support.h"

namespace pf {
namespace {

namespace fs = std::filesystem;
using exr_test::TempDir;

struct PartLayout {
  int x = 0, y = 0, width = 37, height = 23;  // data window; odd sizes cross chunk edges
  bool tiled = false, mipmapped = false;
  std::vector<std::string> channels{"R", "G", "B", "A"};
  bool half = true;
};

// Random values that survive the part's pixel type; a few zeros, negatives and large ones.
std::vector<float> partPixels(const PartLayout& p, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> value(-4.f, 60000.f);
  std::vector<float> pixels(size_t(p.width) * size_t(p.height) * p.channels.size());
  for (size_t i = 0; i < pixels.size(); ++i) {
    float v = i % 11 == 0 ? 0.f : value(random) * (i % 3 == 0 ? 1e-4f : 1.f);
    pixels[i] = p.half ? exr_test::halfRounded(v) : v;
  }
  return pixels;
}

OIIO::ImageSpec specOf(const PartLayout& p, const std::string& compression, int index) {
  OIIO::ImageSpec spec(p.width, p.height, int(p.channels.size()),
                       p.half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
  spec.x = p.x;
  spec.y = p.y;
  spec.full_x = 0;
  spec.full_y = 0;
  spec.full_width = 64;
  spec.full_height = 48;
  spec.channelnames = p.channels;
  spec.attribute("compression", compression);
  if (index > 0) spec.attribute("oiio:subimagename", fmt::format("part{}", index));
  if (p.tiled) {
    spec.tile_width = 16;
    spec.tile_height = 16;
  }
  if (p.mipmapped) {  // MIPMAP_LEVELS, rounded down
    spec.attribute("textureformat", "Plain Texture");
    spec.attribute("openexr:levelmode", 1);
  }
  return spec;
}

// Writes the parts with OpenImageIO (mip levels halve, each with its own values).
void writeFile(const std::string& path, const std::vector<PartLayout>& parts,
               const std::string& compression) {
  std::vector<OIIO::ImageSpec> specs;
  for (size_t i = 0; i < parts.size(); ++i) specs.push_back(specOf(parts[i], compression, int(i)));
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  ASSERT_TRUE(parts.size() == 1 ? out->open(path, specs.front())
                                : out->open(path, int(specs.size()), specs.data()))
      << out->geterror();
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) {
      ASSERT_TRUE(out->open(path, specs[i], OIIO::ImageOutput::AppendSubimage));
    }
    PartLayout level = parts[i];
    for (int l = 0;; ++l) {
      const std::vector<float> pixels = partPixels(level, unsigned(i * 100 + l));
      ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
      if (!level.mipmapped || (level.width == 1 && level.height == 1)) break;
      level.width = std::max(1, level.width / 2);
      level.height = std::max(1, level.height / 2);
      OIIO::ImageSpec s = specOf(level, compression, int(i));
      ASSERT_TRUE(out->open(path, s, OIIO::ImageOutput::AppendMIPLevel)) << out->geterror();
    }
  }
  ASSERT_TRUE(out->close());
}

// OpenImageIO's read of part `part`, level 0, as float.
std::vector<float> oiioPixels(const std::string& path, int part, int& width, int& height,
                              int& channels) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in);
  std::vector<float> pixels;
  if (!in || !in->seek_subimage(part, 0)) return pixels;
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  channels = spec.nchannels;
  pixels.resize(size_t(width) * size_t(height) * size_t(channels));
  EXPECT_TRUE(in->read_image(part, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data()));
  return pixels;
}

bool sameBits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Reads every part through ExrFile, whole and in uneven strips, against OpenImageIO.
void expectAgreement(const std::string& path, size_t partCount, bool fastPathExpected) {
  std::unique_ptr<ExrFile> file = ExrFile::open(path);
  ASSERT_EQ(file->parts().size(), partCount);
  for (size_t part = 0; part < partCount; ++part) {
    int width = 0, height = 0, channels = 0;
    const std::vector<float> expected = oiioPixels(path, int(part), width, height, channels);
    ASSERT_FALSE(expected.empty());
    std::vector<const ChannelInfo*> wanted(size_t(channels), nullptr);
    for (const LayerInfo& layer : file->layers())
      for (const ChannelInfo& c : layer.channels)
        if (c.part == int(part)) wanted[size_t(c.indexInPart)] = &c;
    for (const ChannelInfo* c : wanted) ASSERT_NE(c, nullptr) << path << " part " << part;
    EXPECT_EQ(file->parts()[part].dataWindow.width(), width);
    EXPECT_EQ(file->parts()[part].dataWindow.height(), height);

    std::vector<std::pair<int, int>> strips{{0, height}};
    for (int y = 0; y < height; y += 7) strips.push_back({y, std::min(height, y + 7)});
    strips.push_back({height / 2, height / 2 + 1});
    for (const auto& [y0, y1] : strips) {
      std::vector<float> got;
      file->readChannels(wanted, y0, y1, got);
      ASSERT_EQ(got.size(), size_t(width) * size_t(y1 - y0) * size_t(channels));
      size_t mismatches = 0;
      for (size_t i = 0; i < got.size(); ++i)
        if (!sameBits(got[i], expected[size_t(y0) * size_t(width) * size_t(channels) + i]))
          ++mismatches;
      EXPECT_EQ(mismatches, 0u) << path << " part " << part << " rows " << y0 << "-" << y1;
    }
  }
  if (fastPathExpected) {
    EXPECT_TRUE(file->fallbackNotes().empty()) << path << ": " << file->fallbackNotes().front();
  }
}

const std::vector<std::string> kCompressions{"none",  "rle", "zips", "zip",  "piz",
                                             "pxr24", "b44", "b44a", "dwaa", "dwab"};

// The fast path reads untiled none, zips and zip parts (io/exr_core/); the rest is OIIO.
bool fastPathReads(const std::string& compression, bool tiled) {
  return kExrCoreFastPath && !tiled &&
         (compression == "none" || compression == "zip" || compression == "zips");
}

class ExrReaderAgreement : public ::testing::TestWithParam<std::string> {
 protected:
  TempDir tmp_{"pf-exr-agreement-"};
  std::string file(const std::string& name) const {
    return (tmp_.path() / (GetParam() + "-" + name)).string();
  }
};

TEST_P(ExrReaderAgreement, ScanlineHalfAndFloat) {
  const std::string& compression = GetParam();
  PartLayout half;
  writeFile(file("half.exr"), {half}, compression);
  expectAgreement(file("half.exr"), 1, fastPathReads(compression, false));
  PartLayout single;
  single.half = false;
  single.channels = {"Z"};
  writeFile(file("float.exr"), {single}, compression);
  expectAgreement(file("float.exr"), 1, fastPathReads(compression, false));
}

TEST_P(ExrReaderAgreement, NegativeDataWindowOrigin) {
  PartLayout p;
  p.x = -5;
  p.y = -3;
  p.width = 70;  // overscan: past the display window on every side
  p.height = 55;
  writeFile(file("overscan.exr"), {p}, GetParam());
  expectAgreement(file("overscan.exr"), 1, fastPathReads(GetParam(), false));
}

TEST_P(ExrReaderAgreement, TiledAndMipMapped) {
  PartLayout tiled;
  tiled.tiled = true;
  writeFile(file("tiled.exr"), {tiled}, GetParam());
  expectAgreement(file("tiled.exr"), 1, false);
  PartLayout mip = tiled;
  mip.mipmapped = true;
  mip.half = false;
  writeFile(file("mip.exr"), {mip}, GetParam());
  {  // the file really has its 6 levels (37x23 down to 1x1); passforge reads level 0
    auto in = OIIO::ImageInput::open(file("mip.exr"));
    ASSERT_TRUE(in);
    EXPECT_TRUE(in->seek_subimage(0, 5));
    EXPECT_EQ(in->spec().width, 1);
    EXPECT_FALSE(in->seek_subimage(0, 6));
  }
  expectAgreement(file("mip.exr"), 1, false);
}

TEST_P(ExrReaderAgreement, MultiPartWithDifferentDataWindows) {
  PartLayout beauty;
  PartLayout depth;
  depth.channels = {"Z"};
  depth.half = false;
  PartLayout cropped;  // a part of its own window, as Nuke writes cropped layers
  cropped.x = -2;
  cropped.y = 9;
  cropped.width = 12;
  cropped.height = 5;
  cropped.channels = {"X", "Y", "Z"};
  writeFile(file("multi.exr"), {beauty, depth, cropped}, GetParam());
  expectAgreement(file("multi.exr"), 3, fastPathReads(GetParam(), false));
}

INSTANTIATE_TEST_SUITE_P(EveryCompression, ExrReaderAgreement, ::testing::ValuesIn(kCompressions),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace pf
