// Tests of the ZIP byte transform against the scalar definition.
#include "io/exr_core/zip_bytes.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace pf {
namespace {

// The transform as the OpenEXR layout document states it, byte by byte.
std::vector<uint8_t> referencePredictor(std::vector<uint8_t> data) {
  for (size_t i = 1; i < data.size(); ++i) data[i] = uint8_t(data[i - 1] + data[i] - 128);
  return data;
}

std::vector<uint8_t> referenceInterleave(const std::vector<uint8_t>& split) {
  std::vector<uint8_t> out(split.size());
  const size_t half = (split.size() + 1) / 2;
  for (size_t o = 0; o < out.size(); ++o) out[o] = o % 2 == 0 ? split[o / 2] : split[half + o / 2];
  return out;
}

std::vector<uint8_t> randomBytes(size_t size, unsigned seed) {
  std::mt19937 random(seed);
  std::vector<uint8_t> bytes(size);
  for (uint8_t& b : bytes) b = uint8_t(random());
  return bytes;
}

// Sizes around the 16- and 32-byte blocks, where the vector loops hand over to the tails.
const size_t kSizes[] = {0, 1, 2, 3, 15, 16, 17, 31, 32, 33, 47, 48, 63, 64, 65, 1000, 4097};

TEST(ZipBytes, PredictorMatchesTheByteByByteDefinition) {
  for (size_t size : kSizes) {
    std::vector<uint8_t> data = randomBytes(size, unsigned(size));
    const std::vector<uint8_t> expected = referencePredictor(data);
    undoZipPredictor(data.data(), data.size());
    EXPECT_EQ(data, expected) << "size " << size;
  }
}

TEST(ZipBytes, PredictorCarriesAcrossBlocks) {
  // All 0x81: each byte is the previous plus one, so values wrap through 255 -> 0.
  std::vector<uint8_t> data(600, 0x81);
  data[0] = 250;
  undoZipPredictor(data.data(), data.size());
  for (size_t i = 0; i < data.size(); ++i) ASSERT_EQ(data[i], uint8_t(250 + i)) << i;
}

TEST(ZipBytes, InterleaveMatchesTheDefinition) {
  for (size_t size : kSizes) {
    const std::vector<uint8_t> split = randomBytes(size, unsigned(size) + 7);
    std::vector<uint8_t> out(size, 0xEE);
    interleaveZipHalves(split.data(), size, out.data());
    EXPECT_EQ(out, referenceInterleave(split)) << "size " << size;
  }
}

TEST(ZipBytes, InterleaveOfFourBytes) {
  const uint8_t split[] = {1, 3, 2, 4};
  uint8_t out[4] = {};
  interleaveZipHalves(split, 4, out);
  EXPECT_EQ(std::vector<uint8_t>(out, out + 4), (std::vector<uint8_t>{1, 2, 3, 4}));
}

TEST(ZipBytes, SplitAndPredictorAreUndoneByTheReadersSide) {
  for (size_t size : kSizes) {
    const std::vector<uint8_t> original = randomBytes(size, unsigned(size) + 11);
    std::vector<uint8_t> coded(size);
    splitZipHalves(original.data(), size, coded.data());
    applyZipPredictor(coded.data(), size);
    undoZipPredictor(coded.data(), size);
    std::vector<uint8_t> decoded(size);
    interleaveZipHalves(coded.data(), size, decoded.data());
    EXPECT_EQ(decoded, original) << "size " << size;
  }
}

TEST(ZipBytes, SplitOfFiveBytes) {
  const uint8_t bytes[] = {1, 2, 3, 4, 5};
  uint8_t split[5] = {};
  splitZipHalves(bytes, 5, split);
  EXPECT_EQ(std::vector<uint8_t>(split, split + 5), (std::vector<uint8_t>{1, 3, 5, 2, 4}));
}

}  // namespace
}  // namespace pf
