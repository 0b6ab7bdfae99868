// The one downsampler of passforge's small images (the contact sheet's tiles, the diff
// report's thumbnails): the source arrives in strips of rows, and each source pixel lands
// in one pixel of the small image, where its values are averaged, point-sampled or maxed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "io/strip_channels.h"

namespace pf {

// The finite values one channel held.
struct ValueRange {
  float min = std::numeric_limits<float>::infinity();
  float max = -std::numeric_limits<float>::infinity();
  size_t nonFinite = 0;  // NaN / Inf samples, left out of min/max
  size_t sentinel = 0;   // |v| >= 1e30 (background markers), left out of min/max

  bool empty() const { return !(min <= max); }
};

// Which small-image pixel each source pixel lands in: along each axis, source coordinate
// s lands in min(size - 1, s * numerator / denominator).
struct DownsampleGrid {
  struct Axis {
    int source = 0, size = 0;
    int64_t numerator = 1, denominator = 1;
    int at(int s) const;
  };
  Axis x, y;

  // Boxes of factor x factor source pixels from the top left, the last ones cut by the
  // edge (the diff report's): strips of a multiple of `factor` rows hold whole boxes.
  static DownsampleGrid boxes(int sourceWidth, int sourceHeight, int factor);
  // width x height pixels spread evenly over the source (the contact sheet's).
  static DownsampleGrid spread(int sourceWidth, int sourceHeight, int width, int height);
};

enum class BoxValue {
  Mean,   // the mean of the values that land in a pixel
  First,  // the first value that lands (ids, where a mean means nothing)
  Max,    // the largest value, and 0 when none is larger (errors)
};

struct DownsampleRule {
  BoxValue value = BoxValue::Mean;
  // Leave out NaN, Inf and |v| >= 1e30 (background markers), counted in range(); the
  // range of the values kept is tracked.
  bool finiteOnly = false;
  // Sum in float, not double: the diff report's thumbnails always did, and stay the same.
  bool floatSums = false;
};

class StripDownsampler {
 public:
  StripDownsampler(const DownsampleGrid& grid, int channels, const DownsampleRule& rule);

  // Source rows [y0, y1): the first channels() of `strip`, pixel i = (y - y0) * source
  // width + x. Writes only the small image's rows those source rows land in (and the
  // ranges, under finiteOnly): without finiteOnly, strips that land in different rows may be
  // added from several threads at once.
  void add(const StripChannels& strip, int y0, int y1);

  int width() const { return grid_.x.size; }
  int height() const { return grid_.y.size; }
  int channels() const { return channels_; }
  // Interleaved width*height*channels values (0 where no value landed).
  std::vector<float> pixels() const;
  // The values of one channel kept over the whole source (finiteOnly only).
  const ValueRange& range(int channel) const { return ranges_[size_t(channel)]; }

 private:
  DownsampleGrid grid_;
  int channels_;
  DownsampleRule rule_;
  std::vector<int> columnOf_;  // source x -> small-image x
  std::vector<double> sums_;   // per pixel and channel: the sum, first value or max
  std::vector<unsigned> counts_;
  std::vector<ValueRange> ranges_;  // per channel
};

}  // namespace pf
