// Per-layer comparison statistics, accumulated strip by strip (no I/O here).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "diff/diff_result.h"
#include "diff/thresholds.h"
#include "io/strip_channels.h"

namespace pf {

struct StripGeometry {
  int x0 = 0, y0 = 0;  // display-window coordinates of the strip's first pixel
  int width = 0, rows = 0;
};

// idiff's rule: over when |a-b| > abs and (relative == 0 or |a-b| / mean(|a|,|b|) > relative).
inline bool isOver(const Tolerance& t, double absDiff, float a, float b) {
  if (!(absDiff > t.abs)) return false;
  return t.relative <= 0 ||
         absDiff > t.relative * 0.5 * (std::abs(double(a)) + std::abs(double(b)));
}

// Angle between two 3-vectors in degrees; 0 when both are zero, 180 when only one is.
double angleDegrees(const float* a, size_t strideA, const float* b, size_t strideB);

// The figures gathered from data both files hold bit-for-bit, per channel.
struct IdenticalStats {
  uint64_t finite = 0, nan = 0, inf = 0;
  float peak = 0;  // max finite |value|
};

// One pass over an interleaved buffer of `slots` channels: stats[s] for each channel s.
void scanIdentical(const float* data, size_t pixelCount, size_t slots,
                   std::vector<IdenticalStats>& stats);

// One pass over two interleaved buffers with the same channels: same[s] says whether
// channel s is bit-identical in both, stats[s] describes `ref`'s channel s.
void scanStrip(const float* ref, const float* actual, size_t pixelCount, size_t slots,
               std::vector<IdenticalStats>& stats, std::vector<uint8_t>& same);

class LayerAccumulator {
 public:
  // Angular mode needs exactly 3 channels; with any other count the layer is
  // compared in Tolerance mode and finish() says so in the reasons.
  LayerAccumulator(const LayerThreshold& threshold, size_t channelCount);

  // Adds one strip. When `pixelError` is not null it receives width*rows values: the
  // pixel's error relative to the fail level (1 = at the level), +inf for a NaN mismatch.
  void add(const StripChannels& ref, const StripChannels& actual, const StripGeometry& g,
           float* pixelError);

  // Adds a strip both files hold bit-for-bit (the caller compared the raw data):
  // only the NaN/Inf counts and the peak are gathered.
  void addIdentical(const StripChannels& data, const StripGeometry& g, float* pixelError);
  // The same from figures scanIdentical() gathered, one per channel of this layer.
  void addIdentical(const std::vector<const IdenticalStats*>& channels, const StripGeometry& g,
                    float* pixelError);

  // Appends a later strip's statistics; merging in strip order keeps results
  // independent of which thread ran which strip.
  void merge(const LayerAccumulator& later);

  // Fills channels, counts, identical, worst pixel and the threshold used; the
  // status is left to evaluateLayer().
  void finish(const std::vector<std::string>& channelNames, LayerResult& out) const;

  const LayerThreshold& threshold() const { return threshold_; }
  bool angularFallback() const { return angularFallback_; }

 private:
  struct Sums {
    uint64_t compared = 0;
    double sumAbs = 0, sumSq = 0, sumSmape = 0;
    double maxAbs = 0;
    int maxX = -1, maxY = -1;
    float refAtMax = 0, newAtMax = 0;
    double peak = 0;
    uint64_t overFail = 0, overWarn = 0;
    uint64_t nanRef = 0, nanNew = 0, infRef = 0, infNew = 0;
    uint64_t mismatches = 0;
    int mismatchX = -1, mismatchY = -1;
    float refAtMismatch = 0, newAtMismatch = 0;
    bool identical = true;
  };

  void addDiffering(const StripChannels& ref, const StripChannels& actual, const StripGeometry& g,
                    float* pixelError);

  LayerThreshold threshold_;
  bool angular_ = false;
  bool angularFallback_ = false;
  std::vector<Sums> sums_;
  uint64_t pixels_ = 0, failPixels_ = 0, warnPixels_ = 0;
  double maxAngle_ = 0;
  int angleX_ = -1, angleY_ = -1;
  float angleRef_[3] = {0, 0, 0}, angleNew_[3] = {0, 0, 0};
};

}  // namespace pf
