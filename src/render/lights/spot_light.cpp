// Spot light: a point light limited to a cone around `direction`, with a soft
// edge (`penumbra` degrees wide, inside the cone).
#include <fmt/core.h>

#include "render/lights/light_types.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

constexpr float kDegrees = kPi / 180.f;

class SpotLight final : public Light {
 public:
  SpotLight(const LightDesc& desc, const LightCommon& common)
      : common_(common),
        position_(desc.position),
        axis_(normalize(desc.direction)),
        halfCone_(0.5f * desc.coneDegrees * kDegrees),
        innerCone_(halfCone_ - desc.penumbraDegrees * kDegrees),
        cosHalfCone_(std::cos(halfCone_)) {}

  int sampleCount() const override { return 1; }
  bool sample(const ShadingContext& ctx, int, LightSample& out) const override {
    const Vec3 d = position_ - ctx.hit.P;
    const float distance = length(d);
    if (distance <= 0.f) return false;
    const Vec3 toLight = d / distance;
    const float cosAngle = -dot(axis_, toLight);
    if (cosAngle < cosHalfCone_) return false;
    const float angle = std::acos(std::min(cosAngle, 1.f));
    float weight = 1.f;
    if (angle > innerCone_ && halfCone_ > innerCone_) {  // smoothstep across the penumbra
      const float t = std::clamp((halfCone_ - angle) / (halfCone_ - innerCone_), 0.f, 1.f);
      weight = t * t * (3.f - 2.f * t);
    }
    return finishLightSample(ctx, common_, toLight, distance,
                             common_.color * (weight * common_.falloff.at(distance)), out);
  }

 private:
  LightCommon common_;
  Vec3 position_, axis_;
  float halfCone_, innerCone_, cosHalfCone_;
};

}  // namespace

std::unique_ptr<Light> makeSpotLight(const LightDesc& desc, const LightCommon& common) {
  if (!(desc.coneDegrees > 0.f && desc.coneDegrees <= 180.f))
    throwLightError(desc,
                    fmt::format("cone must be in (0, 180] degrees (got {})", desc.coneDegrees));
  if (!(desc.penumbraDegrees >= 0.f && desc.penumbraDegrees <= 0.5f * desc.coneDegrees))
    throwLightError(desc, fmt::format("penumbra must be in [0, cone / 2] = [0, {}] degrees "
                                      "(got {})",
                                      0.5f * desc.coneDegrees, desc.penumbraDegrees));
  if (length(desc.direction) <= 0.f) throwLightError(desc, "direction must not be zero");
  return std::make_unique<SpotLight>(desc, common);
}

}  // namespace pf
