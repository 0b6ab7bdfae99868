// An integer pixel rectangle: the data and display windows of images, parts and strips.
#pragma once

#include <algorithm>
#include <cstdint>

namespace pf {

// Half-open, like pbrt-v4's Bounds2i and OIIO's ROI: pixels minX <= x < maxX, minY <= y < maxY,
// so width() is maxX - minX. EXR headers store an inclusive max (xMax = minX + width - 1):
// convert where a box2i attribute is read or written (the OIIO ImageSpec x/width and the
// OpenEXRCore exr_attr_box2i_t boundaries).
struct Box2i {
  int minX = 0, minY = 0;
  int maxX = 0, maxY = 0;  // one past the last pixel

  static Box2i fromOriginSize(int x, int y, int width, int height) {
    return {x, y, x + width, y + height};
  }

  int width() const { return maxX - minX; }
  int height() const { return maxY - minY; }
  bool empty() const { return maxX <= minX || maxY <= minY; }
  int64_t area() const { return empty() ? 0 : int64_t(width()) * int64_t(height()); }
  bool contains(int x, int y) const { return x >= minX && x < maxX && y >= minY && y < maxY; }
  bool operator==(const Box2i&) const = default;
};

// The pixels in both; empty() when they do not overlap.
inline Box2i intersect(const Box2i& a, const Box2i& b) {
  return {std::max(a.minX, b.minX), std::max(a.minY, b.minY), std::min(a.maxX, b.maxX),
          std::min(a.maxY, b.maxY)};
}

}  // namespace pf
