// Folds strips of a source image into a small image, pixel by pixel.
#include "io/strip_downsampler.h"

#include <algorithm>
#include <cmath>

namespace pf {

int DownsampleGrid::Axis::at(int s) const {
  return std::min(size - 1, int(int64_t(s) * numerator / denominator));
}

DownsampleGrid DownsampleGrid::boxes(int sourceWidth, int sourceHeight, int factor) {
  auto axis = [factor](int source) {
    return Axis{source, (source + factor - 1) / factor, 1, factor};
  };
  return {axis(sourceWidth), axis(sourceHeight)};
}

DownsampleGrid DownsampleGrid::spread(int sourceWidth, int sourceHeight, int width, int height) {
  return {{sourceWidth, width, width, sourceWidth}, {sourceHeight, height, height, sourceHeight}};
}

StripDownsampler::StripDownsampler(const DownsampleGrid& grid, int channels,
                                   const DownsampleRule& rule)
    : grid_(grid),
      channels_(channels),
      rule_(rule),
      columnOf_(size_t(std::max(grid.x.source, 0))),
      sums_(size_t(grid.x.size) * size_t(grid.y.size) * size_t(channels), 0.0),
      counts_(sums_.size(), 0),
      ranges_(size_t(channels)) {
  for (int x = 0; x < grid.x.source; ++x) columnOf_[size_t(x)] = grid.x.at(x);
}

void StripDownsampler::add(const StripChannels& strip, int y0, int y1) {
  const int sourceWidth = grid_.x.source;
  for (int y = y0; y < y1; ++y) {
    const size_t rowStart = size_t(grid_.y.at(y)) * size_t(width());
    const size_t firstPixel = size_t(y - y0) * size_t(sourceWidth);
    for (int x = 0; x < sourceWidth; ++x) {
      const size_t t = (rowStart + size_t(columnOf_[size_t(x)])) * size_t(channels_);
      const size_t i = firstPixel + size_t(x);
      for (int c = 0; c < channels_; ++c) {
        const float v = strip.channel[size_t(c)][i * strip.stride[size_t(c)]];
        if (rule_.finiteOnly) {
          ValueRange& r = ranges_[size_t(c)];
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
        }
        double& sum = sums_[t + size_t(c)];
        if (rule_.value == BoxValue::Max) {
          sum = std::max(sum, double(v));
          continue;
        }
        unsigned& count = counts_[t + size_t(c)];
        if (rule_.value == BoxValue::First && count > 0) continue;
        // Adding to 0 even for the first value keeps what the sum makes of -0.
        sum = rule_.floatSums ? double(float(sum) + v) : sum + v;
        ++count;
      }
    }
  }
}

std::vector<float> StripDownsampler::pixels() const {
  std::vector<float> out(sums_.size(), 0.f);
  for (size_t i = 0; i < sums_.size(); ++i) {
    if (rule_.value == BoxValue::Max)
      out[i] = float(sums_[i]);
    else if (counts_[i] > 0)
      out[i] = rule_.floatSums ? float(sums_[i]) / float(counts_[i]) : float(sums_[i] / counts_[i]);
  }
  return out;
}

}  // namespace pf
