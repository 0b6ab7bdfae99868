// Area-light sampling shared by rect, disc and sphere lights.
#include "render/lights/light_bases.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "shading/shading_context.h"

namespace pf {

bool AreaLight::sample(const ShadingContext& ctx, int index, LightSample& out) const {
  bool lit = false;
  sampleBatch(ctx, index, 1, &out, &lit);
  return lit;
}

void AreaLight::sampleBatch(const ShadingContext& ctx, int first, int count, LightSample* out,
                            bool* lit) const {
  static_assert(kSampleBatch <= SceneServices::kAnyHitBatch);
  if (count <= 0) return;
  if (count > kSampleBatch) throw std::logic_error("AreaLight::sampleBatch: too many samples");
  const Vec3& P = ctx.hit.P;
  Vec2 u[kSampleBatch];
  ctx.pattern2D(common_.sampleId, SamplePurpose::LightArea, static_cast<uint32_t>(samples_))
      .at(static_cast<uint32_t>(first), count, u);
  // The points, then the vectors from P to them (in place).
  float dx[kSampleBatch], dy[kSampleBatch], dz[kSampleBatch], distance[kSampleBatch];
  pointsOnLight(P, u, count, dx, dy, dz);

  // Distances, as Imath's length(): its exact sqrt, or lengthTiny() below 2 * FLT_MIN.
  int anyTiny = 0;
  for (int k = 0; k < count; ++k) {
    dx[k] = dx[k] - P.x;
    dy[k] = dy[k] - P.y;
    dz[k] = dz[k] - P.z;
    const float length2 = dx[k] * dx[k] + dy[k] * dy[k] + dz[k] * dz[k];
    anyTiny |= length2 < 2.f * std::numeric_limits<float>::min() ? 1 : 0;
    distance[k] = std::sqrt(length2);
  }
  if (anyTiny)
    for (int k = 0; k < count; ++k) distance[k] = Vec3(dx[k], dy[k], dz[k]).length();

  // Directions, the emitter's weight times the falloff, and the cosine at the surface. A flat
  // emitter's cosine toward P is -dot(n, direction): the bits of dot(n, normalize(P - point)).
  const Vec3* n = emitterNormal();
  const Vec3 nn = n ? *n : Vec3(0.f);
  const Vec3& N = ctx.hit.N;
  float scale[kSampleBatch], dotNL[kSampleBatch];  // scale: the emitter's weight * falloff
  common_.falloff.atEach(distance, count, scale);
  for (int k = 0; k < count; ++k) {
    dx[k] = dx[k] / distance[k];
    dy[k] = dy[k] / distance[k];
    dz[k] = dz[k] / distance[k];
    const float cosine = -(nn.x * dx[k] + nn.y * dy[k] + nn.z * dz[k]);
    const float weight = n ? std::max(0.f, cosine) : 1.f;
    scale[k] = weight > 0.f ? weight * scale[k] : 0.f;
    dotNL[k] = N.x * dx[k] + N.y * dy[k] + N.z * dz[k];
  }

  // The samples that reach the point before shadows: facing it, not black (the tests
  // finishLightSample() makes for one-sample lights).
  const bool shadows = castsShadowRays(ctx, common_);
  Vec3 above, below;
  ctx.spawnOrigins(above, below);
  Vec3 origins[kSampleBatch], dirs[kSampleBatch];
  float lengths[kSampleBatch];
  int sampleOfRay[kSampleBatch];
  int rays = 0;
  for (int k = 0; k < count; ++k) {
    lit[k] = false;
    if (scale[k] <= 0.f || distance[k] <= 0.f || dotNL[k] <= 0.f) continue;
    const Color color = common_.color * scale[k];
    if (color.isBlack()) continue;
    LightSample& s = out[k];
    s.direction = Vec3(dx[k], dy[k], dz[k]);
    s.distance = distance[k];
    s.dotNL = dotNL[k];
    s.color = color;
    s.color.a = 1.f;
    lit[k] = true;
    if (!shadows) continue;
    origins[rays] = ctx.spawnOriginFrom(above, below, s.direction);
    dirs[rays] = s.direction;
    lengths[rays] = shadowRayLength(distance[k]);
    sampleOfRay[rays++] = k;
  }
  if (rays == 0) return;
  bool blocked[kSampleBatch];
  ctx.scene().occludedBatch(origins, dirs, lengths, rays, ctx.hit.time, blocked);
  for (int r = 0; r < rays; ++r)
    if (blocked[r]) lit[sampleOfRay[r]] = false;
}

}  // namespace pf
