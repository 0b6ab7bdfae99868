// Tests of comp thumbnails: box filtering and value ranges.
#include "comp/thumbnail.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pf {
namespace {

TEST(Thumbnail, BoxFiltersAndTracksTheRangeAcrossStrips) {
  // 4x2 source, one channel, value = x + 10 y; thumbnail 2x1.
  std::vector<float> source = {0, 1, 2, 3, 10, 11, 12, 13};
  ThumbnailAccumulator thumb(4, 2, 2, 1, 1, false);
  thumb.add(source.data(), 1, 0, 0, 1);      // row 0
  thumb.add(source.data() + 4, 1, 0, 1, 2);  // row 1, a second strip
  EXPECT_EQ(thumb.pixels(), (std::vector<float>{(0 + 1 + 10 + 11) / 4.f, (2 + 3 + 12 + 13) / 4.f}));
  EXPECT_EQ(thumb.range(0).min, 0.f);
  EXPECT_EQ(thumb.range(0).max, 13.f);
}

TEST(Thumbnail, PointSamplesIdsAndSkipsNonFiniteAndSentinels) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Two interleaved channels (stride 3, offset 1): channel 0 ids, channel 1 depth-like.
  std::vector<float> strip = {9, 5, 1e35f, 9, 7, 2, 9, 3, nan, 9, 3, 4};
  ThumbnailAccumulator thumb(4, 1, 2, 1, 2, true);
  thumb.add(strip.data(), 3, 1, 0, 1);
  EXPECT_EQ(thumb.pixels(), (std::vector<float>{5, 2, 3, 4}));  // first finite sample per pixel
  EXPECT_EQ(thumb.range(0).min, 3.f);
  EXPECT_EQ(thumb.range(0).max, 7.f);
  EXPECT_EQ(thumb.range(1).min, 2.f);
  EXPECT_EQ(thumb.range(1).max, 4.f);
  EXPECT_EQ(thumb.range(1).nonFinite, 1u);
  EXPECT_EQ(thumb.range(1).sentinel, 1u);
  ThumbnailAccumulator empty(1, 1, 1, 1, 1, false);
  std::vector<float> onlyNan = {nan};
  empty.add(onlyNan.data(), 1, 0, 0, 1);
  EXPECT_TRUE(empty.range(0).empty());
  EXPECT_EQ(empty.pixels(), std::vector<float>{0.f});
}

}  // namespace
}  // namespace pf
