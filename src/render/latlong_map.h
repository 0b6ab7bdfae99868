// A lat-long environment image held in memory as float RGB and looked up with
// bilinear filtering: the texture cache's finest level (OCIO-converted to the working
// space), one copy per image shared by every thread and shader, read-only.
//
// Texel (x, y) has its center at s = (x + 0.5) / width, t = (y + 0.5) / height (t = 0 is
// the top row), as in OpenImageIO. s wraps around the horizon; t clamps at the poles
// (the first and last rows hold (nearly) one direction each, so a lookup within half a
// texel of a pole reads that row alone rather than the opposite pole's).
#pragma once

#include <memory>

#include "core/color.h"
#include "core/math.h"
#include "io/texture_cache.h"

namespace pf {

class LatLongMap {
 public:
  // `image` must hold width x height x 3 floats, width and height > 0 (RuntimeError if not).
  explicit LatLongMap(std::shared_ptr<const RgbImage> image);

  // The bilinear blend of the four texels around (s, t), alpha 1. Any finite s wraps;
  // t is clamped to [0, 1]. A NaN or infinite coordinate gives black.
  Color bilinear(Vec2 st) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  std::shared_ptr<const RgbImage> image_;
  const float* rgb_;
  int width_, height_;
};

}  // namespace pf
