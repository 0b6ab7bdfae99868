// Area-light sampling shared by rect, disc and sphere lights.
#include "render/lights/light_bases.h"

#include <stdexcept>

#include "shading/shading_context.h"

namespace pf {

bool AreaLight::unshadowedSample(const ShadingContext& ctx, Vec2 u, LightSample& out) const {
  float weight = 0.f;
  const Vec3 point = pointOnLight(ctx.hit.P, u, weight);
  if (weight <= 0.f) return false;
  const Vec3 d = point - ctx.hit.P;
  const float distance = length(d);
  if (distance <= 0.f) return false;
  return unshadowedLightSample(ctx, d / distance, distance,
                               common_.color * (weight * common_.falloff.at(distance)), out);
}

bool AreaLight::sample(const ShadingContext& ctx, int index, LightSample& out) const {
  const Vec2 u = ctx.sample2D(common_.sampleId, SamplePurpose::LightArea,
                              static_cast<uint32_t>(index), static_cast<uint32_t>(samples_));
  if (!unshadowedSample(ctx, u, out)) return false;
  return !(castsShadowRays(ctx, common_) &&
           ctx.scene().occluded(ctx.spawnOrigin(out.direction), out.direction,
                                shadowRayLength(out.distance), ctx.hit.time));
}

void AreaLight::sampleBatch(const ShadingContext& ctx, int first, int count, LightSample* out,
                            bool* lit) const {
  static_assert(kSampleBatch <= SceneServices::kAnyHitBatch);
  if (count <= 0) return;
  if (count > kSampleBatch) throw std::logic_error("AreaLight::sampleBatch: too many samples");
  Vec2 u[kSampleBatch];
  ctx.pattern2D(common_.sampleId, SamplePurpose::LightArea, static_cast<uint32_t>(samples_))
      .at(static_cast<uint32_t>(first), count, u);
  const bool shadows = castsShadowRays(ctx, common_);
  Vec3 origins[kSampleBatch], dirs[kSampleBatch];
  float lengths[kSampleBatch];
  int sampleOfRay[kSampleBatch];
  int rays = 0;
  for (int k = 0; k < count; ++k) {
    lit[k] = unshadowedSample(ctx, u[k], out[k]);
    if (!lit[k] || !shadows) continue;
    origins[rays] = ctx.spawnOrigin(out[k].direction);
    dirs[rays] = out[k].direction;
    lengths[rays] = shadowRayLength(out[k].distance);
    sampleOfRay[rays++] = k;
  }
  if (rays == 0) return;
  bool blocked[kSampleBatch];
  ctx.scene().occludedBatch(origins, dirs, lengths, rays, ctx.hit.time, blocked);
  for (int r = 0; r < rays; ++r)
    if (blocked[r]) lit[sampleOfRay[r]] = false;
}

}  // namespace pf
