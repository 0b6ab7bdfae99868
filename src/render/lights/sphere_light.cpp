// Sphere area light: centered at `position`, `radius`, emitting in all
// directions. Samples are spread uniformly over the cone of directions the
// sphere covers, so every sample lands on the visible side (no cosine weight).
#include <fmt/core.h>

#include "core/sampling.h"
#include "render/lights/area_light.h"
#include "render/lights/light_types.h"

namespace pf {
namespace {

class SphereLight final : public AreaLight {
 public:
  SphereLight(const LightDesc& desc, const LightCommon& common)
      : AreaLight(common, desc.samples), center_(desc.position), radius_(desc.radius) {}

 protected:
  Vec3 pointOnLight(const Vec3& P, Vec2 s, float& weight) const override {
    weight = 1.f;
    const Vec3 w = center_ - P;
    const float dc = length(w);
    if (dc <= radius_) return center_ + radius_ * uniformSphere(s);  // inside: any point
    const float sin2Max = (radius_ * radius_) / (dc * dc);
    const float cosMax = std::sqrt(std::max(0.f, 1.f - sin2Max));
    const float cosTheta = 1.f - s.x * (1.f - cosMax);
    const float sinTheta = std::sqrt(std::max(0.f, 1.f - cosTheta * cosTheta));
    const float phi = 2.f * kPi * s.y;
    const Vec3 axis = w / dc;
    Vec3 t, b;
    orthonormalBasis(axis, t, b);
    const Vec3 dir =
        toWorld(Vec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta), t, b, axis);
    // Nearest intersection of the ray P + x dir with the sphere.
    const float along = dc * cosTheta;
    const float x =
        along - std::sqrt(std::max(0.f, radius_ * radius_ - dc * dc * sinTheta * sinTheta));
    return P + dir * x;
  }

 private:
  Vec3 center_;
  float radius_;
};

}  // namespace

std::unique_ptr<Light> makeSphereLight(const LightDesc& desc, const LightCommon& common) {
  if (!(desc.radius > 0.f))
    throwLightError(desc, fmt::format("radius must be positive (got {})", desc.radius));
  return std::make_unique<SphereLight>(desc, common);
}

}  // namespace pf
