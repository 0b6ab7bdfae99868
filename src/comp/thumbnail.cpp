// Builds a layer's thumbnail and value range from strips of the full image.
#include "comp/thumbnail.h"

#include <algorithm>
#include <cmath>

namespace pf {

ThumbnailAccumulator::ThumbnailAccumulator(int sourceWidth, int sourceHeight, int width, int height,
                                           int channels, bool pointSample)
    : sourceWidth_(sourceWidth),
      sourceHeight_(sourceHeight),
      width_(width),
      height_(height),
      channels_(channels),
      pointSample_(pointSample),
      columnOf_(sourceWidth),
      sums_(size_t(width) * height * channels, 0.0),
      counts_(size_t(width) * height * channels, 0),
      ranges_(channels) {
  for (int x = 0; x < sourceWidth; ++x)
    columnOf_[x] = std::min(width - 1, int(int64_t(x) * width / sourceWidth));
}

void ThumbnailAccumulator::add(const float* strip, size_t stride, size_t offset, int y0, int y1) {
  for (int y = y0; y < y1; ++y) {
    const int ty = std::min(height_ - 1, int(int64_t(y) * height_ / sourceHeight_));
    const float* row = strip + size_t(y - y0) * sourceWidth_ * stride + offset;
    for (int x = 0; x < sourceWidth_; ++x) {
      const size_t t = (size_t(ty) * width_ + columnOf_[x]) * channels_;
      const float* px = row + size_t(x) * stride;
      for (int c = 0; c < channels_; ++c) {
        const float v = px[c];
        ValueRange& r = ranges_[c];
        if (!std::isfinite(v)) {
          ++r.nonFinite;
          continue;
        }
        if (std::fabs(v) >= 1e30f) {
          ++r.sentinel;
          continue;
        }
        r.min = std::min(r.min, v);
        r.max = std::max(r.max, v);
        if (pointSample_ && counts_[t + c] > 0) continue;
        sums_[t + c] += v;
        ++counts_[t + c];
      }
    }
  }
}

std::vector<float> ThumbnailAccumulator::pixels() const {
  std::vector<float> out(sums_.size(), 0.f);
  for (size_t i = 0; i < sums_.size(); ++i)
    if (counts_[i] > 0) out[i] = float(sums_[i] / counts_[i]);
  return out;
}

}  // namespace pf
