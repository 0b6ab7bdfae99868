// Disc area light: centered at `position`, `radius`, facing `direction`.
#include <fmt/core.h>

#include "core/sampling.h"
#include "render/lights/area_light.h"
#include "render/lights/light_types.h"

namespace pf {
namespace {

class DiscLight final : public AreaLight {
 public:
  DiscLight(const LightDesc& desc, const LightCommon& common)
      : AreaLight(common, desc.samples),
        center_(desc.position),
        normal_(normalize(desc.direction)),
        radius_(desc.radius) {
    orthonormalBasis(normal_, t_, b_);
  }

 protected:
  Vec3 pointOnLight(const Vec3& P, Vec2 s, float& weight) const override {
    const Vec2 d = concentricDisc(s) * radius_;
    const Vec3 point = center_ + d.x * t_ + d.y * b_;
    weight = flatEmitterCosine(normal_, point, P);
    return point;
  }

 private:
  Vec3 center_, normal_, t_, b_;
  float radius_;
};

}  // namespace

std::unique_ptr<Light> makeDiscLight(const LightDesc& desc, const LightCommon& common) {
  if (!(desc.radius > 0.f))
    throwLightError(desc, fmt::format("radius must be positive (got {})", desc.radius));
  if (length(desc.direction) <= 0.f) throwLightError(desc, "direction must not be zero");
  return std::make_unique<DiscLight>(desc, common);
}

}  // namespace pf
