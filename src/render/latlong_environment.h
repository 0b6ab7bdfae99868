// A lat-long (equirectangular) environment image: the texture cache's finest level
// (OCIO-converted at load) held in memory as float RGB, looked up with bilinear
// filtering, wrapping around the horizon and clamping at the poles (render/latlong_map.h).
// Every caller (camera background, glossy, final gather, occlusion) reads the finest
// level, as the TextureSystem lookups with zero footprint did before.
//
// Orientation (Y up, right-handed): the image center (s, t) = (0.5, 0.5) is the
// direction -Z (what the default camera looks at); s grows toward +X, so +X is
// at s = 0.75, -X at 0.25 and +Z at the left/right edge; the top row is +Y.
// `rotation` turns the environment about +Y (right-handed): with 90 degrees the
// image center faces -X.
#pragma once

#include <memory>

#include "core/math.h"
#include "shading/shader.h"

namespace pf {

struct RgbImage;

// Texture coordinates (s, t) (OIIO's convention, t = 0 at the top row) of a
// world direction for an environment rotated by `rotationDegrees` about +Y.
Vec2 latLongCoordinates(const Vec3& direction, float rotationDegrees);
// The rotation's cosine and sine, for many lookups.
struct LatLongRotation {
  float cosine = 1.f, sine = 0.f;
  static LatLongRotation fromDegrees(float degrees);
};
Vec2 latLongCoordinates(const Vec3& direction, const LatLongRotation& rotation);

// A shader returning intensity x the filtered image along ctx.hit.I, alpha 1. `image`
// comes from TextureCache::finestLevelRgb() and is shared, read-only.
std::unique_ptr<Shader> makeLatLongEnvironment(std::shared_ptr<const RgbImage> image,
                                               float intensity, float rotationDegrees);

}  // namespace pf
