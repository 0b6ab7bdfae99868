// A lat-long environment image held in memory, looked up bilinearly.
#include "render/latlong_environment.h"

#include <cmath>

#include "render/latlong_map.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class LatLongEnvironment final : public Shader {
 public:
  LatLongEnvironment(std::shared_ptr<const RgbImage> image, float intensity, float rotation)
      : map_(std::move(image)),
        intensity_(intensity),
        rotation_(LatLongRotation::fromDegrees(rotation)) {}

  Color eval(ShadingContext& ctx) const override {
    Color c = map_.bilinear(latLongCoordinates(ctx.hit.I, rotation_)) * intensity_;
    c.a = 1.f;
    return c;
  }

 private:
  LatLongMap map_;
  float intensity_;
  LatLongRotation rotation_;  // its sine and cosine once, not per lookup
};

}  // namespace

LatLongRotation LatLongRotation::fromDegrees(float degrees) {
  const float a = degrees * (kPi / 180.f);
  return LatLongRotation{std::cos(a), std::sin(a)};
}

Vec2 latLongCoordinates(const Vec3& direction, float rotationDegrees) {
  return latLongCoordinates(direction, LatLongRotation::fromDegrees(rotationDegrees));
}

Vec2 latLongCoordinates(const Vec3& direction, const LatLongRotation& rotation) {
  Vec3 d = normalize(direction);
  // Undo the environment's rotation: look the map up along R_y(-rotation) d.
  const float ca = rotation.cosine, sa = rotation.sine;
  float x = d.x * ca - d.z * sa;
  float z = d.x * sa + d.z * ca;
  float s = 0.5f + std::atan2(x, -z) / (2.f * kPi);
  float t = std::acos(std::clamp(d.y, -1.f, 1.f)) / kPi;
  return Vec2(s, t);
}

std::unique_ptr<Shader> makeLatLongEnvironment(std::shared_ptr<const RgbImage> image,
                                               float intensity, float rotationDegrees) {
  return std::make_unique<LatLongEnvironment>(std::move(image), intensity, rotationDegrees);
}

}  // namespace pf
