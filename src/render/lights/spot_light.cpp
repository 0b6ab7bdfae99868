// Spot light: a point light limited to a cone around `direction`, with a soft
// edge (`penumbra` degrees wide, inside the cone).
#include <fmt/core.h>

#include "render/lights/light_bases.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

constexpr float kDegrees = kPi / 180.f;

class SpotLight final : public SingleSampleLight {
 public:
  SpotLight(const LightInputs& in, const LightCommon& common)
      : SingleSampleLight(common),
        position_(in.vector("position")),
        axis_(normalize(in.vector("direction"))),
        halfCone_(0.5f * in.scalar("cone") * kDegrees),
        innerCone_(halfCone_ - in.scalar("penumbra") * kDegrees),
        cosHalfCone_(std::cos(halfCone_)) {}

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
  Vec3 position_, axis_;
  float halfCone_, innerCone_, cosHalfCone_;
};

// The soft edge lies inside the cone, measured from its edge inward.
void checkPenumbra(const LightInputs& in) {
  const float cone = in.scalar("cone"), penumbra = in.scalar("penumbra");
  if (penumbra > 0.5f * cone)
    in.fail("penumbra", fmt::format("penumbra must be between 0 and half the cone ({}), got {}",
                                    0.5f * cone, penumbra));
}

}  // namespace

const LightType& spotLightType() {
  static const LightType type{
      .name = "spot",
      .summary = "A point light limited to a cone around `direction`, with a soft edge.",
      .params = withFalloff({
          vectorParam("position", Vec3(0.f), "where the light is"),
          vectorParam("direction", Vec3(0.f, -1.f, 0.f), positive(), "where the cone points"),
          scalarParam("cone", 45.f, {0., 180., true}, "full cone angle in degrees"),
          scalarParam("penumbra", 0.f, nonNegative(),
                      "width of the soft edge inside the cone (from its edge inward), in "
                      "degrees; at most half the cone"),
      }),
      .check = checkPenumbra,
      .create = createLightOf<SpotLight>,
  };
  return type;
}

}  // namespace pf
