// Tests of the EXR header check: hostile headers (a 655841x418 window over a tiny file, bad
// chunk tables, deep and subsampled parts, the memory budget) are refused fast with a
// message naming the file; every kind of valid file passes with the right chunk count.
#include "io/exr_header_check.h"

#include <OpenImageIO/deepdata.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "io/exr_reader.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

// The default image-memory budget (core/limits.h): 16 GiB.
constexpr uint64_t kTestImageBudget = uint64_t(16) << 30;

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), std::streamsize(bytes.size()));
}

// One or more parts of `spec`'s size, filled with a ramp.
void writeExr(const std::string& path, const std::vector<OIIO::ImageSpec>& specs) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  for (size_t p = 0; p < specs.size(); ++p) {
    const bool ok = p == 0 ? out->open(path, int(specs.size()), specs.data())
                           : out->open(path, specs[p], OIIO::ImageOutput::AppendSubimage);
    ASSERT_TRUE(ok) << out->geterror();
    const OIIO::ImageSpec& spec = specs[p];
    std::vector<float> pixels(size_t(spec.image_pixels()) * size_t(spec.nchannels));
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = 0.01f * float(i % 97);
    ASSERT_TRUE(out->write_image(OIIO::TypeFloat, pixels.data())) << out->geterror();
  }
  ASSERT_TRUE(out->close()) << out->geterror();
}

OIIO::ImageSpec spec(int w, int h, int channels, const char* compression,
                     OIIO::TypeDesc type = OIIO::TypeHalf) {
  OIIO::ImageSpec s(w, h, channels, type);
  s.attribute("compression", compression);
  return s;
}

// The offset of an attribute's value in `bytes` (after name, type and size).
size_t valueOffset(const std::string& bytes, const std::string& name, const std::string& type) {
  const std::string key = name + std::string(1, '\0') + type + std::string(1, '\0');
  const size_t at = bytes.find(key);
  EXPECT_NE(at, std::string::npos) << name;
  return at + key.size() + 4;
}

void putInt32(std::string& bytes, size_t at, int32_t v) {
  std::memcpy(&bytes[at], &v, 4);
}

std::string checkError(const std::string& path, uint64_t budget = kTestImageBudget) {
  try {
    checkExrFile(path, budget);
  } catch (const RuntimeError& e) {
    return e.what();
  }
  return "";
}

class ExrHeaderCheck : public ::testing::Test {
 protected:
  std::string file(const std::string& name) { return dir.file(name); }
  test::TempDir dir;
};

TEST_F(ExrHeaderCheck, ValidFilesPassWithTheirChunkCounts) {
  writeExr(file("zip.exr"), {spec(16, 40, 4, "zip")});  // 16 lines a chunk: 3 chunks
  ExrHeaderSummary s = checkExrFile(file("zip.exr"), kTestImageBudget);
  EXPECT_EQ(s.parts, 1);
  EXPECT_EQ(s.chunks, 3u);
  EXPECT_EQ(s.decodedBytes, 16u * 40u * 4u * 4u);

  writeExr(file("none.exr"), {spec(5, 9, 3, "none", OIIO::TypeFloat)});
  EXPECT_EQ(checkExrFile(file("none.exr"), kTestImageBudget).chunks, 9u);

  OIIO::ImageSpec tiled = spec(20, 10, 3, "piz");
  tiled.tile_width = 8;
  tiled.tile_height = 4;
  writeExr(file("tiled.exr"), {tiled});
  EXPECT_EQ(checkExrFile(file("tiled.exr"), kTestImageBudget).chunks, 3u * 3u);

  OIIO::ImageSpec second = spec(7, 33, 2, "dwab");  // 256 lines a chunk
  second.full_width = 16;                           // the parts of a file share one display window
  second.full_height = 40;
  second.attribute("name", "second");
  writeExr(file("multi.exr"), {spec(16, 40, 4, "zips"), second});
  s = checkExrFile(file("multi.exr"), kTestImageBudget);
  EXPECT_EQ(s.parts, 2);
  EXPECT_EQ(s.chunks, 40u + 1u);
}

TEST_F(ExrHeaderCheck, MipMappedTilesCountEveryLevel) {
  // 20x10 in 8x4 tiles, levels 20x10, 10x5, 5x2, 2x1, 1x1 (rounded down): 9+4+1+1+1 tiles.
  OIIO::ImageBuf image(OIIO::ImageSpec(20, 10, 1, OIIO::TypeFloat));
  OIIO::ImageBufAlgo::fill(image, {0.5f});
  OIIO::ImageSpec config;
  config.tile_width = 8;
  config.tile_height = 4;
  config.attribute("compression", "zip");
  ASSERT_TRUE(OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, image,
                                               file("mip.exr"), config))
      << OIIO::geterror();
  EXPECT_EQ(checkExrFile(file("mip.exr"), kTestImageBudget).chunks, 9u + 4u + 1u + 1u + 1u);
  EXPECT_EQ(ExrFile::open(file("mip.exr"))->parts().size(), 1u);
}

// The file: a valid 16x418 zip EXR whose header now declares 655841x418. diff and
// sheet used to run for minutes and map 15 GB; the check refuses it at once.
TEST_F(ExrHeaderCheck, HugeWindowOverATinyFileIsRefusedAtOnce) {
  writeExr(file("base.exr"), {spec(16, 418, 4, "zip", OIIO::TypeFloat)});
  std::string bytes = readBytes(file("base.exr"));
  const size_t window = valueOffset(bytes, "dataWindow", "box2i");
  putInt32(bytes, window + 8, 655840);
  writeBytes(file("hostile.exr"), bytes);

  const auto start = std::chrono::steady_clock::now();
  const std::string error = checkError(file("hostile.exr"));
  EXPECT_THAT(error, AllOf(HasSubstr(file("hostile.exr")), HasSubstr("655841x418"),
                           HasSubstr("zip cannot decode"), HasSubstr("655841x16 pixels")));
  try {
    ExrFile::open(file("hostile.exr"));
    ADD_FAILURE() << "opened";
  } catch (const RuntimeError& e) {
    EXPECT_EQ(std::string(e.what()), error);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));

  // Also when the height makes the chunk table run past the end of the file.
  bytes = readBytes(file("base.exr"));
  putInt32(bytes, window + 12, 418 * 1000 - 1);  // 26125 chunks in a file of ~2 KB
  writeBytes(file("tall.exr"), bytes);
  EXPECT_THAT(checkError(file("tall.exr")),
              AllOf(HasSubstr(file("tall.exr")), HasSubstr("16x418000"), HasSubstr("cannot hold")));
}

TEST_F(ExrHeaderCheck, TheMemoryBudgetNamesTheLimitAndTheVariable) {
  writeExr(file("plate.exr"), {spec(64, 64, 4, "zip")});
  EXPECT_EQ(checkError(file("plate.exr"), 64 * 64 * 4 * 4), "");
  EXPECT_THAT(checkError(file("plate.exr"), 64 * 64 * 4 * 4 - 1),
              AllOf(HasSubstr(file("plate.exr")), HasSubstr("64x64, 4 channels"),
                    HasSubstr("image-memory limit"),
                    HasSubstr("--limit image_memory=<GiB> (or PASSFORGE_LIMIT_IMAGE_MEMORY)")));

  ASSERT_EQ(setenv("PASSFORGE_LIMIT_IMAGE_MEMORY", "0.000001", 1), 0);  // ~1 KiB
  EXPECT_THAT(
      [&] {
        try {
          ExrFile::open(file("plate.exr"));
        } catch (const RuntimeError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("image-memory limit"));
  ASSERT_EQ(setenv("PASSFORGE_LIMIT_IMAGE_MEMORY", "0.5", 1), 0);
  EXPECT_EQ(maxImageMemoryBytes(), uint64_t(1) << 29);
  for (const char* bad : {"lots", "-1", "0", "1e400", "2GiB"}) {
    ASSERT_EQ(setenv("PASSFORGE_LIMIT_IMAGE_MEMORY", bad, 1), 0);
    EXPECT_THROW(maxImageMemoryBytes(), InputError) << bad;
  }
  ASSERT_EQ(unsetenv("PASSFORGE_LIMIT_IMAGE_MEMORY"), 0);
  EXPECT_EQ(maxImageMemoryBytes(), uint64_t(16) << 30);
}

TEST_F(ExrHeaderCheck, BrokenChunkTablesAreRefused) {
  writeExr(file("base.exr"), {spec(8, 40, 3, "zip")});
  const std::string base = readBytes(file("base.exr"));
  const size_t size = base.size();
  // The offset table follows the header: 3 entries of 8 bytes.
  ExrHeaderSummary s = checkExrFile(file("base.exr"), kTestImageBudget);
  ASSERT_EQ(s.chunks, 3u);
  const size_t first = size_t(s.headerBytes);

  std::string unfinished = base;
  std::memset(&unfinished[first + 8], 0, 8);  // the second entry
  writeBytes(file("unfinished.exr"), unfinished);
  EXPECT_THAT(checkError(file("unfinished.exr")),
              AllOf(HasSubstr(file("unfinished.exr")), HasSubstr("chunk 1 of 3"),
                    HasSubstr("did not finish")));

  std::string outside = base;
  const uint64_t far = uint64_t(size) + 100;
  std::memcpy(&outside[first + 16], &far, 8);
  writeBytes(file("outside.exr"), outside);
  EXPECT_THAT(checkError(file("outside.exr")),
              AllOf(HasSubstr("chunk 2 of 3"), HasSubstr("outside the chunks")));

  std::string inHeader = base;
  const uint64_t early = 10;
  std::memcpy(&inHeader[first], &early, 8);
  writeBytes(file("in-header.exr"), inHeader);
  EXPECT_THAT(checkError(file("in-header.exr")), HasSubstr("chunk 0 of 3"));

  // A cut anywhere in the chunks: the last chunk runs past the end of the file.
  writeBytes(file("cut.exr"), base.substr(0, size - 5));
  EXPECT_THAT(checkError(file("cut.exr")),
              AllOf(HasSubstr("chunk 2 of 3"), HasSubstr("past the end of the file")));
  // A cut in the header or the table.
  for (size_t cut : {size_t(3), size_t(40), first - 1, first + 12}) {
    writeBytes(file("short.exr"), base.substr(0, cut));
    EXPECT_THAT(checkError(file("short.exr")), HasSubstr(file("short.exr"))) << cut;
  }
}

TEST_F(ExrHeaderCheck, MultiPartChunkCountMustMatchTheWindow) {
  writeExr(file("multi.exr"), {spec(8, 20, 3, "none"), spec(8, 20, 3, "none")});
  std::string bytes = readBytes(file("multi.exr"));
  const size_t count = valueOffset(bytes, "chunkCount", "int");
  putInt32(bytes, count, 19);
  writeBytes(file("count.exr"), bytes);
  EXPECT_THAT(
      checkError(file("count.exr")),
      AllOf(HasSubstr("part 0"), HasSubstr("chunkCount attribute says 19"), HasSubstr("needs 20")));
}

TEST_F(ExrHeaderCheck, DeepAndSubsampledPartsAreRefusedClearly) {
  OIIO::ImageSpec deep = spec(4, 4, 2, "zips", OIIO::TypeFloat);
  deep.deep = true;
  {
    auto out = OIIO::ImageOutput::create(file("deep.exr"));
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(file("deep.exr"), deep)) << out->geterror();
    OIIO::DeepData data(deep);
    for (int p = 0; p < 16; ++p) data.set_samples(p, 1);
    ASSERT_TRUE(out->write_deep_image(data)) << out->geterror();
    ASSERT_TRUE(out->close());
  }
  EXPECT_THAT(checkError(file("deep.exr")), AllOf(HasSubstr(file("deep.exr")), HasSubstr("deep")));

  // Luminance/chroma: RY and BY sampled 2x2 (patched into a file written 1x1).
  writeExr(file("yc.exr"), {spec(8, 8, 3, "none")});
  std::string bytes = readBytes(file("yc.exr"));
  const size_t channels = valueOffset(bytes, "channels", "chlist");
  const size_t g = bytes.find(std::string("G\0", 2), channels);
  ASSERT_NE(g, std::string::npos);
  putInt32(bytes, g + 2 + 8, 2);
  putInt32(bytes, g + 2 + 12, 2);
  writeBytes(file("yc-sub.exr"), bytes);
  EXPECT_THAT(checkError(file("yc-sub.exr")),
              AllOf(HasSubstr("channel 'G' is subsampled 2x2"), HasSubstr("luminance/chroma")));
}

TEST_F(ExrHeaderCheck, NotAnExrNamesTheFile) {
  writeBytes(file("text.exr"), "this is not an EXR");
  EXPECT_THAT(checkError(file("text.exr")),
              AllOf(HasSubstr(file("text.exr")), HasSubstr("not an OpenEXR")));
  writeBytes(file("empty.exr"), "");
  EXPECT_THAT(checkError(file("empty.exr")), HasSubstr(file("empty.exr")));
  const std::string bytes = "\x76\x2f\x31\x01\x02\x00\x00\x00" + std::string(64, 'a');
  writeBytes(file("endless-name.exr"), bytes);
  EXPECT_THAT(checkError(file("endless-name.exr")), HasSubstr("longer than 31 characters"));
}

}  // namespace
}  // namespace pf
