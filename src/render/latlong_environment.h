// A lat-long (equirectangular) environment image, looked up through the
// TextureCache (OCIO-converted at load, tiled, mip-mapped; OIIO bilinear
// lookups in the finest level, wrapping around the horizon).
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

class TextureCache;

// Texture coordinates (s, t) (OIIO's convention, t = 0 at the top row) of a
// world direction for an environment rotated by `rotationDegrees` about +Y.
Vec2 latLongCoordinates(const Vec3& direction, float rotationDegrees);

// A shader returning intensity x the filtered image along ctx.hit.I, alpha 1.
// `handle` comes from textures.acquire(); the cache must outlive the shader.
std::unique_ptr<Shader> makeLatLongEnvironment(const TextureCache& textures, int handle,
                                               float intensity, float rotationDegrees);

}  // namespace pf
