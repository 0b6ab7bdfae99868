// What every light shares: falloff over distance and the shadow test.
#include "shading/light.h"

#include <algorithm>

#include "shading/light_type.h"
#include "shading/shading_context.h"

namespace pf {

namespace {

float inverseSquare(float distance) {
  return 1.f / std::max(distance * distance, 1e-12f);
}

}  // namespace

Falloff Falloff::fromInputs(const LightInputs& inputs) {
  Falloff f;
  if (!inputs.declares("falloff")) return f;
  const std::string& mode = inputs.string("falloff");
  if (mode == "inverse_square") {
    f.mode_ = Mode::InverseSquare;
  } else if (mode == "linear") {
    f.mode_ = Mode::Linear;
    f.start_ = inputs.scalar("falloff_start");
    f.stop_ = inputs.scalar("falloff_stop");
  }
  return f;
}

float Falloff::at(float distance) const {
  switch (mode_) {
    case Mode::None:
      return 1.f;
    case Mode::InverseSquare:
      return inverseSquare(distance);
    case Mode::Linear:
      if (distance <= start_) return 1.f;
      if (distance >= stop_) return 0.f;
      return (stop_ - distance) / (stop_ - start_);
  }
  return 1.f;
}

void Falloff::atEach(const float* distance, int count, float* out) const {
  switch (mode_) {
    case Mode::None:
      for (int k = 0; k < count; ++k) out[k] = 1.f;
      return;
    case Mode::InverseSquare:
      for (int k = 0; k < count; ++k) out[k] = inverseSquare(distance[k]);
      return;
    case Mode::Linear:
      for (int k = 0; k < count; ++k) out[k] = at(distance[k]);
      return;
  }
}

void Light::sampleBatch(const ShadingContext& ctx, int first, int count, LightSample* out,
                        bool* lit) const {
  for (int k = 0; k < count; ++k) lit[k] = sample(ctx, first + k, out[k]);
}

namespace {

// finishLightSample() without the shadow test: fills `out` and returns false when the
// light is below the surface or black.
bool unshadowedLightSample(const ShadingContext& ctx, const Vec3& dir, float distance,
                           const Color& color, LightSample& out) {
  out.direction = dir;
  out.distance = distance;
  out.dotNL = dot(ctx.hit.N, dir);
  // Below the surface the shader skips the sample anyway: spare the shadow ray.
  if (out.dotNL <= 0.f || color.isBlack()) return false;
  out.color = color;
  out.color.a = 1.f;
  return true;
}

}  // namespace

bool castsShadowRays(const ShadingContext& ctx, const LightCommon& light) {
  return light.castsShadows && ctx.scene().shadowsEnabled();
}

bool finishLightSample(const ShadingContext& ctx, const LightCommon& light, const Vec3& dir,
                       float distance, const Color& color, LightSample& out) {
  if (!unshadowedLightSample(ctx, dir, distance, color, out)) return false;
  return !(
      castsShadowRays(ctx, light) &&
      ctx.scene().occluded(ctx.spawnOrigin(dir), dir, shadowRayLength(distance), ctx.hit.time));
}

}  // namespace pf
