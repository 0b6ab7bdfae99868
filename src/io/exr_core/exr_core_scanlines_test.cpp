// The fast scanline decoder against OIIO's reading of the same files.
#include "io/exr_core/exr_core_scanlines.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <openexr.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "io/exr_test_support.h"

namespace pf {
namespace {

using exr_test::TempDir;

constexpr int kWidth = 37, kHeight = 41;  // not multiples of the 16-row ZIP chunk
constexpr float kUntouched = -12345.f;

struct TestChannel {
  std::string name;
  OIIO::TypeDesc type;
};

const std::vector<TestChannel> kChannels = {{"R", OIIO::TypeHalf},
                                            {"G", OIIO::TypeHalf},
                                            {"depth.Z", OIIO::TypeFloat},
                                            {"A", OIIO::TypeFloat}};

// The same channels, all float: with noise in every bit, no chunk compresses.
const std::vector<TestChannel> kFloatChannels = {{"R", OIIO::TypeFloat},
                                                 {"G", OIIO::TypeFloat},
                                                 {"depth.Z", OIIO::TypeFloat},
                                                 {"A", OIIO::TypeFloat}};

// Smooth values compress; `noise` (random bits, finite) makes float chunks incompressible,
// so the writer stores them raw.
std::vector<float> makePixels(size_t channels, bool noise) {
  std::mt19937 random(7);
  std::vector<float> pixels(size_t(kWidth) * kHeight * channels);
  for (size_t i = 0; i < pixels.size(); ++i) {
    uint32_t bits = uint32_t(random());
    if ((bits & 0x7f800000u) == 0x7f800000u) bits ^= 0x40000000u;  // no Inf/NaN
    float value;
    std::memcpy(&value, &bits, 4);
    pixels[i] = noise ? value : 0.25f + 0.001f * float(i % 997) - 0.01f * float(i % 7);
  }
  return pixels;
}

void writeFile(const std::string& path, const std::string& compression, bool noise,
               bool tiled = false, const std::vector<TestChannel>& channels = kChannels) {
  OIIO::ImageSpec spec(kWidth, kHeight, int(channels.size()), OIIO::TypeFloat);
  spec.x = 3;
  spec.y = -5;  // the data window need not start at 0
  spec.channelnames.clear();
  for (const TestChannel& c : channels) {
    spec.channelnames.push_back(c.name);
    spec.channelformats.push_back(c.type);
  }
  spec.alpha_channel = -1;
  spec.attribute("compression", compression);
  if (tiled) spec.tile_width = spec.tile_height = 16;
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec)) << OIIO::geterror();
  const std::vector<float> pixels = makePixels(channels.size(), noise);
  ASSERT_TRUE(out->write_image(OIIO::TypeFloat, pixels.data()));
  ASSERT_TRUE(out->close());
}

// Rows [y0, y1) of every channel through OIIO, interleaved in the file's channel order.
std::vector<float> oiioRows(const std::string& path, int y0, int y1) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> rows(size_t(spec.width) * size_t(y1 - y0) * size_t(spec.nchannels));
  EXPECT_TRUE(in->read_scanlines(0, 0, spec.y + y0, spec.y + y1, 0, 0, spec.nchannels,
                                 OIIO::TypeFloat, rows.data()));
  return rows;
}

// Decodes rows [y0, y1) into slots 1.. of a stride-6 buffer in reverse channel order and
// checks every value against OIIO, and that slots 0 and 5 stay untouched.
void expectSameAsOiio(const std::string& path, int y0, int y1) {
  auto core = ExrCoreScanlines::open(path);
  ASSERT_NE(core, nullptr);
  std::vector<ChannelTarget> targets;
  for (size_t c = 0; c < kChannels.size(); ++c)
    targets.push_back({kChannels[c].name, kChannels.size() - c});
  ASSERT_TRUE(core->handles(0, targets));
  const size_t stride = 6;
  std::vector<float> out(size_t(kWidth) * size_t(y1 - y0) * stride, kUntouched);
  std::string error;
  ASSERT_TRUE(core->readRows(0, y0, y1, targets, stride, out.data(), error)) << error;

  // OIIO orders a part's channels R, G, B, A first; find each by name.
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  const std::vector<float> expected = oiioRows(path, y0, y1);
  const size_t n = size_t(in->spec().nchannels);
  for (size_t p = 0; p < size_t(kWidth) * size_t(y1 - y0); ++p) {
    ASSERT_EQ(out[p * stride], kUntouched);
    ASSERT_EQ(out[p * stride + 5], kUntouched);
    for (const ChannelTarget& t : targets) {
      const size_t c = size_t(in->spec().channelindex(t.name));
      ASSERT_EQ(out[p * stride + t.offset], expected[p * n + c])
          << path << " pixel " << p << " channel " << t.name;
    }
  }
}

TEST(ExrCoreScanlines, ZipMatchesOiioOnWholeAndPartialChunks) {
  TempDir dir;
  writeFile(dir.file("zip.exr"), "zip", false);
  expectSameAsOiio(dir.file("zip.exr"), 0, kHeight);
  expectSameAsOiio(dir.file("zip.exr"), 3, 37);   // starts and ends inside chunks
  expectSameAsOiio(dir.file("zip.exr"), 16, 32);  // exactly one chunk
  expectSameAsOiio(dir.file("zip.exr"), 40, 41);  // the short last chunk
}

TEST(ExrCoreScanlines, IncompressibleChunksStoredRawMatchOiio) {
  TempDir dir;
  const std::string path = dir.file("noise.exr");
  writeFile(path, "zip", true, false, kFloatChannels);
  // The writer stores a chunk raw when deflate does not shrink it: make sure that happened.
  exr_context_t context = nullptr;
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  ASSERT_EQ(exr_start_read(&context, path.c_str(), &init), EXR_ERR_SUCCESS);
  exr_chunk_info_t chunk;
  ASSERT_EQ(exr_read_scanline_chunk_info(context, 0, -5, &chunk), EXR_ERR_SUCCESS);
  EXPECT_EQ(chunk.packed_size, chunk.unpacked_size);
  exr_finish(&context);
  expectSameAsOiio(path, 0, kHeight);
}

TEST(ExrCoreScanlines, ZipsAndUncompressedMatchOiio) {
  TempDir dir;
  writeFile(dir.file("zips.exr"), "zips", false);
  writeFile(dir.file("none.exr"), "none", false);
  expectSameAsOiio(dir.file("zips.exr"), 2, 19);
  expectSameAsOiio(dir.file("none.exr"), 0, kHeight);
}

TEST(ExrCoreScanlines, LeavesOtherCompressionsTilesAndUintToOiio) {
  TempDir dir;
  writeFile(dir.file("piz.exr"), "piz", false);
  writeFile(dir.file("tiled.exr"), "zip", false, true);
  writeFile(dir.file("uint.exr"), "zip", false, false, {{"id", OIIO::TypeUInt}});
  const std::vector<ChannelTarget> rg = {{"R", 0}, {"G", 1}};
  EXPECT_FALSE(ExrCoreScanlines::open(dir.file("piz.exr"))->handles(0, rg));
  EXPECT_FALSE(ExrCoreScanlines::open(dir.file("tiled.exr"))->handles(0, rg));
  EXPECT_FALSE(ExrCoreScanlines::open(dir.file("uint.exr"))->handles(0, {{"id", 0}}));
  EXPECT_FALSE(ExrCoreScanlines::open(dir.file("piz.exr"))->handles(0, {{"nope", 0}}));
  EXPECT_FALSE(ExrCoreScanlines::open(dir.file("piz.exr"))->handles(1, rg));  // no part 1
}

TEST(ExrCoreScanlines, SaysWhyItLeavesAPartToOiio) {
  TempDir dir;
  writeFile(dir.file("piz.exr"), "piz", false);
  writeFile(dir.file("tiled.exr"), "zip", false, true);
  writeFile(dir.file("zip.exr"), "zip", false);
  const std::vector<ChannelTarget> rg = {{"R", 0}, {"G", 1}};
  std::string why;
  EXPECT_FALSE(ExrCoreScanlines::open(dir.file("piz.exr"))->handles(0, rg, why));
  EXPECT_EQ(why, "its compression is not none, zips or zip");
  EXPECT_FALSE(ExrCoreScanlines::open(dir.file("tiled.exr"))->handles(0, rg, why));
  EXPECT_EQ(why, "the part is tiled (the fast path reads scanline parts)");
  EXPECT_FALSE(ExrCoreScanlines::open(dir.file("zip.exr"))->handles(0, {{"nope", 0}}, why));
  EXPECT_EQ(why, "channel 'nope' is subsampled, uint or unknown to OpenEXRCore");
}

TEST(ExrCoreScanlines, TruncatedFileFailsWithAMessage) {
  TempDir dir;
  const std::string path = dir.file("cut.exr");
  writeFile(dir.file("whole.exr"), "zip", true, false, kFloatChannels);
  std::ifstream whole(dir.file("whole.exr"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(whole)), std::istreambuf_iterator<char>());
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() * 2 / 3));

  auto core = ExrCoreScanlines::open(path);
  ASSERT_NE(core, nullptr);  // the header is intact; the chunks are not
  std::vector<float> out(size_t(kWidth) * kHeight * 1);
  std::string error;
  EXPECT_FALSE(core->readRows(0, 0, kHeight, {{"A", 0}}, 1, out.data(), error));
  EXPECT_FALSE(error.empty());
}

TEST(ExrCoreScanlines, NotAnExrIsNotOpened) {
  TempDir dir;
  std::ofstream(dir.file("text.exr")) << "not an EXR file\n";
  EXPECT_EQ(ExrCoreScanlines::open(dir.file("text.exr")), nullptr);
  EXPECT_EQ(ExrCoreScanlines::open(dir.file("missing.exr")), nullptr);
}

}  // namespace
}  // namespace pf
