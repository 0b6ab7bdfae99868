// Metrics and verdicts on in-memory strips (no files).
#include "diff/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "diff/verdict.h"

namespace pf {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// Interleaved pixels of one layer: values[pixel * channels + c].
struct Buffer {
  std::vector<float> values;
  size_t channels;
  StripChannels view() const {
    StripChannels v;
    for (size_t c = 0; c < channels; ++c) {
      v.channel.push_back(values.data() + c);
      v.stride.push_back(channels);
    }
    return v;
  }
};

LayerResult compare(const Buffer& a, const Buffer& b, const LayerThreshold& t, int width,
                    std::vector<std::string> names, int x0 = 0, int y0 = 0) {
  const int rows = int(a.values.size() / a.channels) / width;
  LayerAccumulator acc(t, a.channels);
  acc.add(a.view(), b.view(), StripGeometry{x0, y0, width, rows}, nullptr);
  LayerResult r;
  r.name = "layer";
  acc.finish(names, r);
  evaluateLayer(r);
  return r;
}

LayerThreshold tolerance(double fail, double relative = 0, double percent = 0,
                         double hard = kUnlimited) {
  LayerThreshold t;
  t.mode = CompareMode::Tolerance;
  t.fail = {fail, relative, percent, hard};
  t.warn = {0, 0, 0, kUnlimited};
  return t;
}

Buffer ramp(size_t pixels, size_t channels) {
  Buffer b{std::vector<float>(pixels * channels), channels};
  for (size_t i = 0; i < b.values.size(); ++i) b.values[i] = 0.25f + 0.01f * float(i);
  return b;
}

TEST(DiffMetrics, IdenticalDataHasZeroErrorInfinitePsnrAndPasses) {
  Buffer a = ramp(12, 3);
  LayerResult r = compare(a, a, tolerance(0), 4, {"R", "G", "B"});
  EXPECT_EQ(r.status, DiffStatus::Pass);
  EXPECT_TRUE(r.identical);
  EXPECT_EQ(r.pixels, 12u);
  ASSERT_EQ(r.channels.size(), 3u);
  for (const ChannelResult& c : r.channels) {
    EXPECT_TRUE(c.identical);
    EXPECT_EQ(c.maxAbs, 0.0);
    EXPECT_EQ(c.compared, 12u);
    EXPECT_TRUE(std::isinf(c.psnr));
  }
  EXPECT_EQ(r.worst.x, -1);
}

TEST(DiffMetrics, OnePixelChangeReportsPixelChannelAndValues) {
  Buffer a = ramp(12, 3), b = a;
  const size_t pixel = 1 * 4 + 2;  // (2, 1) in a 4-wide strip
  b.values[pixel * 3 + 1] += 0.5f;
  LayerResult r = compare(a, b, tolerance(0.01), 4, {"R", "G", "B"}, 10, 20);
  EXPECT_EQ(r.status, DiffStatus::Fail);
  EXPECT_FALSE(r.identical);
  EXPECT_EQ(r.failPixels, 1u);
  const ChannelResult& g = r.channels[1];
  EXPECT_FALSE(g.identical);
  EXPECT_TRUE(r.channels[0].identical);
  EXPECT_FLOAT_EQ(float(g.maxAbs), 0.5f);
  EXPECT_EQ(g.maxX, 12);  // display coordinates: strip origin (10, 20) + (2, 1)
  EXPECT_EQ(g.maxY, 21);
  EXPECT_EQ(g.refAtMax, a.values[pixel * 3 + 1]);
  EXPECT_EQ(g.newAtMax, b.values[pixel * 3 + 1]);
  EXPECT_EQ(r.worst.channel, "G");
  EXPECT_EQ(r.worst.x, 12);
  // Mean over the 12 pixels of channel G, RMSE = sqrt(0.25 / 12).
  EXPECT_NEAR(g.meanAbs, 0.5 / 12, 1e-6);
  EXPECT_NEAR(g.rmse, std::sqrt(0.25 / 12), 1e-6);
  ASSERT_EQ(r.reasons.size(), 1u);
  EXPECT_NE(r.reasons[0].find("(12, 21) channel G"), std::string::npos) << r.reasons[0];
  EXPECT_NE(r.reasons[0].find("1 pixel "), std::string::npos) << r.reasons[0];
}

TEST(DiffMetrics, SmapeAndPsnrFollowTheirDefinitions) {
  Buffer a{{1.f, 2.f, 0.f, 4.f}, 1}, b{{1.5f, 2.f, 0.f, 2.f}, 1};
  LayerResult r = compare(a, b, tolerance(10), 4, {"Y"});
  const ChannelResult& c = r.channels[0];
  // |a-b| / ((|a|+|b|)/2): 0.5/1.25, 0, 0 (both zero), 2/3
  EXPECT_NEAR(c.smape, (0.4 + 2.0 / 3.0) / 4.0, 1e-9);
  const double rmse = std::sqrt((0.25 + 4.0) / 4.0);
  EXPECT_NEAR(c.rmse, rmse, 1e-9);
  EXPECT_NEAR(c.psnr, 20 * std::log10(4.0 / rmse), 1e-9);  // peak = max |value|
  EXPECT_EQ(r.status, DiffStatus::Warn);                   // below fail 10, above warn 0
}

TEST(DiffMetrics, NanAgainstNumberFailsButNanAgainstNanMatches) {
  Buffer a{{0.1f, kNaN, 0.3f, kInf}, 1}, b = a;
  LayerResult same = compare(a, b, tolerance(0), 4, {"Z"});
  EXPECT_EQ(same.status, DiffStatus::Pass);
  EXPECT_EQ(same.channels[0].nanRef, 1u);
  EXPECT_EQ(same.channels[0].nanNew, 1u);
  EXPECT_EQ(same.channels[0].infRef, 1u);
  EXPECT_EQ(same.channels[0].nonFiniteMismatches, 0u);

  b.values[2] = kNaN;  // a number in the reference, NaN in the new file
  // Even with thresholds that allow everything else.
  LayerResult r = compare(a, b, tolerance(1e9, 0, 100), 4, {"Z"});
  EXPECT_EQ(r.status, DiffStatus::Fail);
  EXPECT_EQ(r.channels[0].nanNew, 2u);
  EXPECT_EQ(r.channels[0].nonFiniteMismatches, 1u);
  EXPECT_EQ(r.channels[0].mismatchX, 2);
  EXPECT_EQ(r.worst.x, 2);
  EXPECT_TRUE(std::isinf(r.worst.error));
  ASSERT_FALSE(r.reasons.empty());
  EXPECT_NE(r.reasons[0].find("NaN mismatch in channel Z"), std::string::npos) << r.reasons[0];
  EXPECT_NE(r.reasons[0].find("reference 0.3, new NaN"), std::string::npos) << r.reasons[0];

  // +Inf against -Inf is a mismatch too.
  Buffer c = a;
  c.values[3] = -kInf;
  EXPECT_EQ(compare(a, c, tolerance(1e9, 0, 100), 4, {"Z"}).status, DiffStatus::Fail);
}

TEST(DiffMetrics, RelativeCriterionFollowsIdiff) {
  // |a-b| = 0.1: over abs 0.05; relative to mean(|a|,|b|): 0.1/10.05 < 0.02 for the
  // bright pixel, 0.1/0.15 > 0.02 for the dark one.
  Buffer a{{10.f, 0.1f}, 1}, b{{10.1f, 0.2f}, 1};
  LayerResult r = compare(a, b, tolerance(0.05, 0.02), 2, {"R"});
  EXPECT_EQ(r.failPixels, 1u);
  EXPECT_EQ(r.status, DiffStatus::Fail);
  // Without the relative criterion both pixels are over.
  EXPECT_EQ(compare(a, b, tolerance(0.05), 2, {"R"}).failPixels, 2u);
}

TEST(DiffMetrics, FailPercentAllowsThatShareOfPixels) {
  Buffer a = ramp(100, 1), b = a;
  for (int i = 0; i < 3; ++i) b.values[size_t(i) * 7] += 1.f;
  EXPECT_EQ(compare(a, b, tolerance(0.1, 0, 3.0), 10, {"Y"}).status, DiffStatus::Warn);
  EXPECT_EQ(compare(a, b, tolerance(0.1, 0, 2.9), 10, {"Y"}).status, DiffStatus::Fail);
  // hardFail catches a single large error even when the percentage allows it.
  LayerResult hard = compare(a, b, tolerance(0.1, 0, 50, 0.5), 10, {"Y"});
  EXPECT_EQ(hard.status, DiffStatus::Fail);
  EXPECT_NE(hard.reasons.back().find("exceeds hardFail 0.5"), std::string::npos)
      << hard.reasons.back();
}

TEST(DiffMetrics, PixelCountsOncePerPixelAcrossChannels) {
  Buffer a = ramp(4, 3), b = a;
  for (size_t c = 0; c < 3; ++c) b.values[3 + c] += 1.f;  // all channels of pixel 1
  LayerResult r = compare(a, b, tolerance(0.1), 4, {"R", "G", "B"});
  EXPECT_EQ(r.failPixels, 1u);
  for (const ChannelResult& c : r.channels) EXPECT_EQ(c.overFail, 1u);
}

TEST(DiffMetrics, ExactModeFailsOnAnyDifference) {
  Buffer a{{3.f, 4.f}, 1}, b{{3.f, 4.0000005f}, 1};
  LayerThreshold t;
  t.mode = CompareMode::Exact;
  EXPECT_EQ(compare(a, b, t, 2, {"id"}).status, DiffStatus::Fail);
  EXPECT_EQ(compare(a, a, t, 2, {"id"}).status, DiffStatus::Pass);
  // -0 and +0 are the same number, though not the same bits.
  Buffer z{{0.f, 1.f}, 1}, nz{{-0.f, 1.f}, 1};
  LayerResult r = compare(z, nz, t, 2, {"id"});
  EXPECT_EQ(r.status, DiffStatus::Pass);
  EXPECT_FALSE(r.identical);
}

TEST(DiffMetrics, AngleBetweenVectors) {
  const float x[3] = {1, 0, 0}, y[3] = {0, 2, 0}, zero[3] = {0, 0, 0};
  EXPECT_NEAR(angleDegrees(x, 1, y, 1), 90.0, 1e-9);
  EXPECT_NEAR(angleDegrees(x, 1, x, 1), 0.0, 1e-9);
  EXPECT_EQ(angleDegrees(zero, 1, zero, 1), 0.0);
  EXPECT_EQ(angleDegrees(zero, 1, x, 1), 180.0);
  const float d = 0.001f;  // tiny angles stay accurate
  const float tilted[3] = {std::cos(d), std::sin(d), 0};
  EXPECT_NEAR(angleDegrees(x, 1, tilted, 1), d * 180.0 / 3.14159265358979, 1e-5);
}

TEST(DiffMetrics, AngularModeJudgesNormalsByDegrees) {
  auto rotated = [](float degrees) {
    const float r = degrees * 3.14159265f / 180.f;
    return Buffer{{0, 0, 1, std::sin(r), 0, std::cos(r)}, 3};
  };
  Buffer a{{0, 0, 1, 0, 0, 1}, 3};
  LayerThreshold t;
  t.mode = CompareMode::Angular;
  t.fail = {0.5, 0, 0, kUnlimited};
  t.warn = {0.01, 0, 0, kUnlimited};
  LayerResult small = compare(a, rotated(0.3f), t, 2, {"X", "Y", "Z"});
  EXPECT_EQ(small.status, DiffStatus::Warn);
  EXPECT_NEAR(small.maxAngle, 0.3, 1e-3);
  LayerResult large = compare(a, rotated(2.f), t, 2, {"X", "Y", "Z"});
  EXPECT_EQ(large.status, DiffStatus::Fail);
  EXPECT_EQ(large.worst.channel, "angle");
  EXPECT_EQ(large.worst.x, 1);
  ASSERT_EQ(large.worst.actual.size(), 3u);
  EXPECT_NEAR(large.maxAngle, 2.0, 1e-3);
  EXPECT_NE(large.reasons[0].find("over the fail level (0.5 degrees); max angle "),
            std::string::npos)
      << large.reasons[0];
}

TEST(DiffMetrics, AngularModeWithTwoChannelsFallsBackToTolerance) {
  LayerThreshold t;
  t.mode = CompareMode::Angular;
  LayerAccumulator acc(t, 2);
  EXPECT_TRUE(acc.angularFallback());
  EXPECT_EQ(acc.threshold().mode, CompareMode::Tolerance);
}

TEST(DiffMetrics, MergingStripsMatchesOneStrip) {
  Buffer a = ramp(40, 2), b = a;
  b.values[5] += 0.3f;
  b.values[61] -= 0.7f;
  b.values[70] = kNaN;
  const LayerThreshold t = tolerance(0.1);
  LayerAccumulator whole(t, 2);
  whole.add(a.view(), b.view(), StripGeometry{0, 0, 4, 10}, nullptr);
  LayerAccumulator merged(t, 2);
  for (int s = 0; s < 5; ++s) {
    Buffer sa{std::vector<float>(a.values.begin() + s * 16, a.values.begin() + s * 16 + 16), 2};
    Buffer sb{std::vector<float>(b.values.begin() + s * 16, b.values.begin() + s * 16 + 16), 2};
    LayerAccumulator strip(t, 2);
    strip.add(sa.view(), sb.view(), StripGeometry{0, 2 * s, 4, 2}, nullptr);
    merged.merge(strip);
  }
  LayerResult r1, r2;
  whole.finish({"U", "V"}, r1);
  merged.finish({"U", "V"}, r2);
  EXPECT_EQ(r1.failPixels, r2.failPixels);
  EXPECT_EQ(r1.pixels, r2.pixels);
  for (size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(r1.channels[c].maxAbs, r2.channels[c].maxAbs);
    EXPECT_EQ(r1.channels[c].maxX, r2.channels[c].maxX);
    EXPECT_EQ(r1.channels[c].maxY, r2.channels[c].maxY);
    EXPECT_NEAR(r1.channels[c].meanAbs, r2.channels[c].meanAbs, 1e-12);
    EXPECT_EQ(r1.channels[c].nanNew, r2.channels[c].nanNew);
    EXPECT_EQ(r1.channels[c].mismatchY, r2.channels[c].mismatchY);
  }
  EXPECT_EQ(r1.channels[0].nonFiniteMismatches, 1u);
}

TEST(DiffMetrics, IdenticalShortcutStillCountsNonFinite) {
  Buffer a{{1.f, kNaN, kInf, 2.f}, 1};
  LayerAccumulator acc(tolerance(0), 1);
  acc.addIdentical(a.view(), StripGeometry{0, 0, 4, 1}, nullptr);
  LayerResult r;
  acc.finish({"Z"}, r);
  EXPECT_TRUE(r.identical);
  EXPECT_EQ(r.channels[0].nanRef, 1u);
  EXPECT_EQ(r.channels[0].nanNew, 1u);
  EXPECT_EQ(r.channels[0].infNew, 1u);
  EXPECT_EQ(r.channels[0].compared, 2u);
}

TEST(DiffMetrics, ScanIdenticalCountsPerInterleavedChannel) {
  const std::vector<float> data = {1.f, -kInf, -3.f, kNaN, 0.5f, 2.f};  // 3 pixels x 2
  std::vector<IdenticalStats> stats;
  scanIdentical(data.data(), 3, 2, stats);
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_EQ(stats[0].finite, 3u);
  EXPECT_EQ(stats[0].peak, 3.f);
  EXPECT_EQ(stats[1].finite, 1u);
  EXPECT_EQ(stats[1].nan, 1u);
  EXPECT_EQ(stats[1].inf, 1u);
  EXPECT_EQ(stats[1].peak, 2.f);
}

TEST(DiffMetrics, PixelErrorIsRelativeToTheFailLevel) {
  Buffer a{{0.f, 0.f, 0.f}, 1}, b{{0.f, 0.05f, kNaN}, 1};
  LayerAccumulator acc(tolerance(0.1), 1);
  std::vector<float> error(3, -1.f);
  acc.add(a.view(), b.view(), StripGeometry{0, 0, 3, 1}, error.data());
  EXPECT_EQ(error[0], 0.f);
  EXPECT_NEAR(error[1], 0.5f, 1e-6);
  EXPECT_TRUE(std::isinf(error[2]));
}

TEST(DiffExitCode, OrderOfSeverity) {
  DiffResult r;
  EXPECT_EQ(diffExitCode(r, true), 0);
  r.status = DiffStatus::Warn;
  EXPECT_EQ(diffExitCode(r, false), 0);
  EXPECT_EQ(diffExitCode(r, true), 1);
  r.status = DiffStatus::Fail;
  EXPECT_EQ(diffExitCode(r, true), 2);
  r.layout.addedLayers = {"extra"};
  EXPECT_EQ(diffExitCode(r, true), 3);
  r.allowAddedLayers = true;
  EXPECT_EQ(diffExitCode(r, true), 2);
  r.layout.missingLayers = {"depth"};
  EXPECT_EQ(diffExitCode(r, true), 3);
  r.readable = false;
  EXPECT_EQ(diffExitCode(r, true), 4);
}

}  // namespace
}  // namespace pf
