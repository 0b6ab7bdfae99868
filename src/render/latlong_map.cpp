// Bilinear lookups in an in-memory lat-long image: wrap in s, clamp in t.
#include "render/latlong_map.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace pf {

LatLongMap::LatLongMap(std::shared_ptr<const RgbImage> image) : image_(std::move(image)) {
  if (!image_ || image_->width <= 0 || image_->height <= 0 ||
      image_->rgb.size() != size_t(image_->width) * size_t(image_->height) * 3)
    throw RuntimeError(fmt::format("lat-long map: an image of {}x{} with {} floats",
                                   image_ ? image_->width : 0, image_ ? image_->height : 0,
                                   image_ ? image_->rgb.size() : 0));
  rgb_ = image_->rgb.data();
  width_ = image_->width;
  height_ = image_->height;
}

Color LatLongMap::bilinear(Vec2 st) const {
  if (!std::isfinite(st.x) || !std::isfinite(st.y)) return Color(0.f, 0.f, 0.f, 1.f);
  const float w = static_cast<float>(width_), h = static_cast<float>(height_);
  // Continuous texel coordinates, texel centers at integers; s brought into [0, 1) first
  // so any finite s wraps and the index arithmetic below stays in range.
  const float x = (st.x - std::floor(st.x)) * w - 0.5f;
  const float y = std::clamp(st.y, 0.f, 1.f) * h - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float ax = x - fx, ay = y - fy;
  int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  int x1 = x0 + 1, y1 = y0 + 1;
  // x in [-0.5, w - 0.5): x0 in [-1, w - 1], x1 in [0, w] (rounding can reach w).
  if (x0 < 0) x0 += width_;
  if (x0 >= width_) x0 -= width_;
  if (x1 >= width_) x1 -= width_;
  y0 = std::clamp(y0, 0, height_ - 1);
  y1 = std::clamp(y1, 0, height_ - 1);
  const float* r0 = rgb_ + size_t(y0) * size_t(width_) * 3;
  const float* r1 = rgb_ + size_t(y1) * size_t(width_) * 3;
  const float* t00 = r0 + x0 * 3;
  const float* t10 = r0 + x1 * 3;
  const float* t01 = r1 + x0 * 3;
  const float* t11 = r1 + x1 * 3;
  const float w00 = (1.f - ax) * (1.f - ay), w10 = ax * (1.f - ay);
  const float w01 = (1.f - ax) * ay, w11 = ax * ay;
  return Color(w00 * t00[0] + w10 * t10[0] + w01 * t01[0] + w11 * t11[0],
               w00 * t00[1] + w10 * t10[1] + w01 * t01[1] + w11 * t11[1],
               w00 * t00[2] + w10 * t10[2] + w01 * t01[2] + w11 * t11[2], 1.f);
}

}  // namespace pf
