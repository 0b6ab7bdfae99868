// Final gathering: a one-bounce cosine-weighted diffuse gather at camera hits.
#include "render/final_gather.h"

#include "core/hash.h"
#include "core/sampling.h"
#include "render/render_scene.h"

namespace pf {
namespace {

// Keys the gather's sample pattern (not a shader node: gathering is the renderer's).
constexpr uint64_t kGatherPatternId = 0x66696e616c5f6761ull;  // "final_ga"

}  // namespace

bool isFinalGatherPoint(const RenderScene& scene, const ShadingContext& ctx) {
  return scene.finalGatherEnabled() && !ctx.insideFinalGather && ctx.depth() == 0;
}

FinalGatherResult gatherFinal(const RenderScene& scene, const ShadingContext& ctx) {
  FinalGatherResult out;
  if (!isFinalGatherPoint(scene, ctx)) return out;
  const FinalGatherDesc& fg = scene.options().finalGather;
  const uint32_t n = static_cast<uint32_t>(std::max(fg.rays, 1));
  const SurfacePoint& hit = ctx.hit;
  Vec3 t, b;
  orthonormalBasis(hit.N, t, b);

  Color sum(0.f, 0.f, 0.f, 0.f);
  uint32_t counted = 0, open = 0;
  const ShaderPattern2D pattern = ctx.pattern2D(kGatherPatternId, SamplePurpose::FinalGather, n);
  for (uint32_t i = 0; i < n; ++i) {
    const Vec2 u = pattern.at(i);
    const Vec3 d = normalize(toWorld(cosineHemisphere(u), t, b, hit.N));
    // Below the geometric surface (a bumped normal): not a direction of this side.
    if (dot(d, hit.Ng) <= 0.f) continue;
    ++counted;
    ShadingContext c = ctx.child(hashValues(kGatherPatternId, i));
    c.insideFinalGather = true;
    Color radiance;
    if (scene.intersect(ctx.spawnOrigin(d), d, 0.f, fg.maxDistance, ctx.hit.time,
                        RayKind::FinalGather, c.hit)) {
      radiance = scene.shadeSurface(c);
    } else {
      radiance = scene.environment(ctx, d, nullptr);
      ++open;
    }
    sum += Color(radiance.r, radiance.g, radiance.b, 0.f);
  }
  out.valid = true;
  if (counted > 0) {
    out.irradiance = sum / static_cast<float>(counted);
    out.occlusion = static_cast<float>(open) / static_cast<float>(counted);
  }
  return out;
}

}  // namespace pf
