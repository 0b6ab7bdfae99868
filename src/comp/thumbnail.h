// A small version of one layer, built from strips of the full image, plus the range of
// its values: what the contact sheet shows for that layer.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace pf {

struct ValueRange {
  float min = std::numeric_limits<float>::infinity();
  float max = -std::numeric_limits<float>::infinity();
  size_t nonFinite = 0;  // NaN / Inf samples, left out of min/max
  size_t sentinel = 0;   // |v| >= 1e30 (background markers), left out of min/max

  bool empty() const { return !(min <= max); }
};

class ThumbnailAccumulator {
 public:
  // `pointSample`: keep one source value per thumbnail pixel (for ids, where a mean means
  // nothing) instead of the box-filtered mean.
  ThumbnailAccumulator(int sourceWidth, int sourceHeight, int width, int height, int channels,
                       bool pointSample);

  // Rows [y0, y1) of the source: pixel p's channel c is strip[p * stride + offset + c].
  void add(const float* strip, size_t stride, size_t offset, int y0, int y1);

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  // Interleaved width*height*channels values (0 where no finite sample landed).
  std::vector<float> pixels() const;
  // The finite values of one channel over the whole source.
  const ValueRange& range(int channel) const { return ranges_[channel]; }

 private:
  int sourceWidth_, sourceHeight_, width_, height_, channels_;
  bool pointSample_;
  std::vector<int> columnOf_;  // source x -> thumbnail x
  std::vector<double> sums_;   // per thumbnail pixel and channel
  std::vector<unsigned> counts_;
  std::vector<ValueRange> ranges_;  // per channel
};

}  // namespace pf
