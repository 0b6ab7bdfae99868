// A lat-long environment image looked up through the texture cache.
#include "render/latlong_environment.h"

#include <cmath>

#include "io/texture_cache.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class LatLongEnvironment final : public Shader {
 public:
  LatLongEnvironment(const TextureCache& textures, int handle, float intensity, float rotation)
      : textures_(textures), handle_(handle), intensity_(intensity), rotation_(rotation) {
    // s wraps around the horizon; at the poles the periodic wrap only blends
    // within the first/last texel row, which all map to (nearly) one direction.
    options_.wrap = TextureWrap::Periodic;
    // Bilinear: environment lookups are as frequent as glossy rays, and bicubic
    // made the glossy benchmark ~30% slower for no visible gain in reflections.
    options_.filter = TextureFilter::Bilinear;
  }

  Color eval(ShadingContext& ctx) const override {
    Color c = textures_.lookup(handle_, latLongCoordinates(ctx.hit.I, rotation_), options_);
    c = c * intensity_;
    c.a = 1.f;
    return c;
  }

 private:
  const TextureCache& textures_;
  int handle_;
  float intensity_, rotation_;
  TextureLookupOptions options_;
};

}  // namespace

Vec2 latLongCoordinates(const Vec3& direction, float rotationDegrees) {
  Vec3 d = normalize(direction);
  // Undo the environment's rotation: look the map up along R_y(-rotation) d.
  float a = rotationDegrees * (kPi / 180.f);
  float ca = std::cos(a), sa = std::sin(a);
  float x = d.x * ca - d.z * sa;
  float z = d.x * sa + d.z * ca;
  float s = 0.5f + std::atan2(x, -z) / (2.f * kPi);
  float t = std::acos(std::clamp(d.y, -1.f, 1.f)) / kPi;
  return Vec2(s, t);
}

std::unique_ptr<Shader> makeLatLongEnvironment(const TextureCache& textures, int handle,
                                               float intensity, float rotationDegrees) {
  return std::make_unique<LatLongEnvironment>(textures, handle, intensity, rotationDegrees);
}

}  // namespace pf
