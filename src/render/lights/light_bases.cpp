// Area-light sampling shared by rect, disc and sphere lights.
#include "render/lights/light_bases.h"

#include "shading/shading_context.h"

namespace pf {

bool AreaLight::sample(const ShadingContext& ctx, int index, LightSample& out) const {
  const Vec2 u = ctx.sample2D(common_.sampleId, SamplePurpose::LightArea,
                              static_cast<uint32_t>(index), static_cast<uint32_t>(samples_));
  float weight = 0.f;
  const Vec3 point = pointOnLight(ctx.hit.P, u, weight);
  if (weight <= 0.f) return false;
  const Vec3 d = point - ctx.hit.P;
  const float distance = length(d);
  if (distance <= 0.f) return false;
  return finishLightSample(ctx, common_, d / distance, distance,
                           common_.color * (weight * common_.falloff.at(distance)), out);
}

}  // namespace pf
