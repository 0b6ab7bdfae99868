// Tests of the strip downsampler: box filtering, point sampling, maxima and value ranges.
#include "io/strip_downsampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pf {
namespace {

DownsampleRule sheetRule(BoxValue value) {
  DownsampleRule rule;
  rule.value = value;
  rule.finiteOnly = true;
  return rule;
}

TEST(StripDownsampler, BoxFiltersAndTracksTheRangeAcrossStrips) {
  // 4x2 source, one channel, value = x + 10 y; thumbnail 2x1.
  std::vector<float> source = {0, 1, 2, 3, 10, 11, 12, 13};
  StripDownsampler thumb(DownsampleGrid::spread(4, 2, 2, 1), 1, sheetRule(BoxValue::Mean));
  thumb.add(interleavedChannels(source.data(), 1, {0}), 0, 1);      // row 0
  thumb.add(interleavedChannels(source.data() + 4, 1, {0}), 1, 2);  // row 1, a second strip
  EXPECT_EQ(thumb.pixels(), (std::vector<float>{(0 + 1 + 10 + 11) / 4.f, (2 + 3 + 12 + 13) / 4.f}));
  EXPECT_EQ(thumb.range(0).min, 0.f);
  EXPECT_EQ(thumb.range(0).max, 13.f);
}

TEST(StripDownsampler, PointSamplesIdsAndSkipsNonFiniteAndSentinels) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Two interleaved channels (stride 3, slots 1 and 2): channel 0 ids, channel 1 depth-like.
  std::vector<float> strip = {9, 5, 1e35f, 9, 7, 2, 9, 3, nan, 9, 3, 4};
  StripDownsampler thumb(DownsampleGrid::spread(4, 1, 2, 1), 2, sheetRule(BoxValue::First));
  thumb.add(interleavedChannels(strip.data(), 3, {1, 2}), 0, 1);
  EXPECT_EQ(thumb.pixels(), (std::vector<float>{5, 2, 3, 4}));  // first finite sample per pixel
  EXPECT_EQ(thumb.range(0).min, 3.f);
  EXPECT_EQ(thumb.range(0).max, 7.f);
  EXPECT_EQ(thumb.range(1).min, 2.f);
  EXPECT_EQ(thumb.range(1).max, 4.f);
  EXPECT_EQ(thumb.range(1).nonFinite, 1u);
  EXPECT_EQ(thumb.range(1).sentinel, 1u);
  StripDownsampler empty(DownsampleGrid::spread(1, 1, 1, 1), 1, sheetRule(BoxValue::Mean));
  std::vector<float> onlyNan = {nan};
  empty.add(interleavedChannels(onlyNan.data(), 1, {0}), 0, 1);
  EXPECT_TRUE(empty.range(0).empty());
  EXPECT_EQ(empty.pixels(), std::vector<float>{0.f});
}

// The diff report's rule: factor x factor boxes cut by the edge, every value kept (a NaN
// shows), sums in float.
TEST(StripDownsampler, BoxesOfAFactorKeepEveryValueAndSumInFloat) {
  const DownsampleGrid grid = DownsampleGrid::boxes(5, 3, 2);
  EXPECT_EQ(grid.x.size, 3);
  EXPECT_EQ(grid.y.size, 2);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // 5x3, value = x + 10 y, except a NaN at (4, 2).
  std::vector<float> source = {0, 1, 2, 3, 4, 10, 11, 12, 13, 14, 20, 21, 22, 23, nan};
  DownsampleRule rule;
  rule.floatSums = true;
  StripDownsampler mean(grid, 1, rule);
  mean.add(interleavedChannels(source.data(), 1, {0}), 0, 2);
  mean.add(interleavedChannels(source.data() + 10, 1, {0}), 2, 3);
  const std::vector<float> p = mean.pixels();
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0], (0.f + 1.f + 10.f + 11.f) / 4.f);
  EXPECT_EQ(p[2], (4.f + 14.f) / 2.f);  // the last column of boxes is one pixel wide
  EXPECT_EQ(p[3], (20.f + 21.f) / 2.f);
  EXPECT_TRUE(std::isnan(p[5]));

  // Float sums: 2^24 + 1 + 1 stays 2^24 in float, not in double.
  std::vector<float> big = {16777216.f, 1.f, 1.f};
  StripDownsampler inFloat(DownsampleGrid::boxes(3, 1, 3), 1, rule);
  inFloat.add(interleavedChannels(big.data(), 1, {0}), 0, 1);
  EXPECT_EQ(inFloat.pixels()[0], 16777216.f / 3.f);
  StripDownsampler inDouble(DownsampleGrid::boxes(3, 1, 3), 1, DownsampleRule{});
  inDouble.add(interleavedChannels(big.data(), 1, {0}), 0, 1);
  EXPECT_EQ(inDouble.pixels()[0], 5592406.f);
  EXPECT_NE(inFloat.pixels()[0], inDouble.pixels()[0]);
}

TEST(StripDownsampler, MaxKeepsTheLargestValueAndIgnoresNaN) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> errors = {0.5f, nan, 2.f, 0.25f, -1.f, -2.f, inf, 0.f};
  DownsampleRule rule;
  rule.value = BoxValue::Max;
  StripDownsampler box(DownsampleGrid::boxes(8, 1, 2), 1, rule);
  box.add(interleavedChannels(errors.data(), 1, {0}), 0, 1);
  EXPECT_EQ(box.pixels(), (std::vector<float>{0.5f, 2.f, 0.f, inf}));
}

}  // namespace
}  // namespace pf
